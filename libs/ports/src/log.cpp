#include "vtloc/ports/log.h"

#include <cstdio>
#include <cstdlib>
#include <mutex>

#include "vtloc/ports/log_rate_limiter.h"

namespace vtloc::ports {

struct LogComponent::Limiter {
  std::mutex mutex;
  LogRateLimiter limiter;
  double per_second;
};

LogComponent::LogComponent(std::string name, std::optional<LogRate> warn_rate, LogLevel level)
    : name_(std::move(name)), level_(level) {
  if (warn_rate) {
    limiter_.reset(new Limiter{
        {}, LogRateLimiter(warn_rate->per_second, warn_rate->burst), warn_rate->per_second});
  }
}

LogComponent::~LogComponent() = default;

void LogComponent::emit(std::string_view msg) const {
  std::string line = name_;
  line += ": ";
  line += msg;
  line.push_back('\n');
  std::fwrite(line.data(), 1, line.size(), stderr);  // one write per line: no interleaving
  std::fflush(stderr);
}

void LogComponent::info(std::string_view msg) const {
  if (level() >= LogLevel::warn) emit(msg);
}

void LogComponent::warn(std::string_view msg) const {
  if (level() < LogLevel::warn) return;
  if (limiter_) {
    std::uint64_t suppressed = 0;
    {
      const std::lock_guard<std::mutex> lock(limiter_->mutex);
      if (!limiter_->limiter.allow(LogRateLimiter::Clock::now())) return;
      suppressed = limiter_->limiter.take_suppressed();
    }
    if (suppressed > 0) {
      std::string note = std::to_string(suppressed);  // appended, not "(" + ...: GCC 12 -Wrestrict
      note.append(" warnings suppressed (more than ");
      note.append(std::to_string(static_cast<long long>(limiter_->per_second)));
      note.append(" per second)");
      emit(note);
    }
  }
  emit(msg);
}

void LogComponent::debug(std::string_view msg) const {
  if (level() >= LogLevel::debug) emit(msg);
}

namespace {
LogLevel level_from_env() {
  const char* v = std::getenv("VTLOC_PORTS_LOG");
  if (v == nullptr) return LogLevel::warn;
  const std::string s(v);
  if (s == "quiet") return LogLevel::quiet;
  if (s == "debug") return LogLevel::debug;
  return LogLevel::warn;
}
LogComponent& ports_component() {
  static LogComponent c("vtloc-ports", LogRate{20.0, 50.0}, level_from_env());
  return c;
}
}  // namespace

const LogComponent& ports_log() { return ports_component(); }
void set_log_level(LogLevel l) { ports_component().set_level(l); }
LogLevel log_level() { return ports_log().level(); }

}  // namespace vtloc::ports
