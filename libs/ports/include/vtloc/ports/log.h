#pragma once
// Named log components: every line on stderr is "<name>: <message>", written in one call so that
// lines of concurrent threads never interleave. A component may rate-limit its warnings (a peer
// that sends garbage fast must not flood the log): refused warnings are counted, and the next one
// that passes is preceded by how many were suppressed. Each daemon has one component named after
// it; the port layer's own is ports_log() ("vtloc-ports", level from $VTLOC_PORTS_LOG =
// quiet|warn|debug, default warn; warnings at most 20 per second after a burst of 50).
#include <atomic>
#include <memory>
#include <optional>
#include <string>
#include <string_view>

namespace vtloc::ports {

enum class LogLevel { quiet = 0, warn = 1, debug = 2 };

/// Token-bucket bounds for a component's warnings (see LogRateLimiter).
struct LogRate {
  double per_second = 20.0;
  double burst = 50.0;
};

class LogComponent {
 public:
  /// `name` prefixes every line; `warn_rate` bounds warn() (none: every warning is written).
  explicit LogComponent(std::string name, std::optional<LogRate> warn_rate = std::nullopt,
                        LogLevel level = LogLevel::warn);
  ~LogComponent();
  LogComponent(const LogComponent&) = delete;
  LogComponent& operator=(const LogComponent&) = delete;

  /// What the process does (started, ready, finished): written unless the level is quiet.
  void info(std::string_view msg) const;
  /// Something went wrong but the process goes on: as info(), within the rate limit if any.
  void warn(std::string_view msg) const;
  /// Written only at LogLevel::debug.
  void debug(std::string_view msg) const;

  void set_level(LogLevel l) { level_ = l; }
  LogLevel level() const { return level_.load(); }
  const std::string& name() const { return name_; }

 private:
  void emit(std::string_view msg) const;
  struct Limiter;
  std::string name_;
  std::atomic<LogLevel> level_;
  std::unique_ptr<Limiter> limiter_;
};

/// The port layer's component.
const LogComponent& ports_log();
void set_log_level(LogLevel l);  // of ports_log()
LogLevel log_level();
inline void log_warn(std::string_view msg) { ports_log().warn(msg); }
inline void log_debug(std::string_view msg) { ports_log().debug(msg); }

}  // namespace vtloc::ports
