#include "vtloc/ports/log.h"

#include <atomic>
#include <cstdio>
#include <cstdlib>
#include <mutex>
#include <string>

#include "vtloc/ports/log_rate_limiter.h"

namespace vtloc::ports {
namespace {
LogLevel from_env() {
  const char* v = std::getenv("VTLOC_PORTS_LOG");
  if (v == nullptr) return LogLevel::warn;
  std::string s(v);
  if (s == "quiet") return LogLevel::quiet;
  if (s == "debug") return LogLevel::debug;
  return LogLevel::warn;
}
std::atomic<LogLevel>& level() {
  static std::atomic<LogLevel> l{from_env()};
  return l;
}
void emit(std::string_view msg) {
  std::string line = "[ports] ";
  line += msg;
  line.push_back('\n');
  std::fwrite(line.data(), 1, line.size(), stderr);  // one write per line: no interleaving
}
}  // namespace

void set_log_level(LogLevel l) { level() = l; }
LogLevel log_level() { return level(); }
void log_warn(std::string_view msg) {
  if (level() < LogLevel::warn) return;
  // Warnings are mostly about what peers send; a flood of garbage must not flood stderr.
  static std::mutex mutex;
  static LogRateLimiter limiter(/*per_second=*/20.0, /*burst=*/50.0);
  std::uint64_t suppressed = 0;
  {
    const std::lock_guard<std::mutex> lock(mutex);
    if (!limiter.allow(LogRateLimiter::Clock::now())) return;
    suppressed = limiter.take_suppressed();
  }
  if (suppressed > 0) {
    std::string note = std::to_string(suppressed);  // appended, not "(" + ...: GCC 12 -Wrestrict
    note.append(" warnings suppressed (more than 20 per second)");
    emit(note);
  }
  emit(msg);
}
void log_debug(std::string_view msg) {
  if (level() >= LogLevel::debug) emit(msg);
}

}  // namespace vtloc::ports
