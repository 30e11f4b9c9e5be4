#include "vtloc/ports/log.h"

#include <atomic>
#include <cstdio>
#include <cstdlib>
#include <string>

namespace vtloc::ports {
namespace {
LogLevel fromEnv() {
  const char* v = std::getenv("VTLOC_PORTS_LOG");
  if (v == nullptr) return LogLevel::warn;
  std::string s(v);
  if (s == "quiet") return LogLevel::quiet;
  if (s == "debug") return LogLevel::debug;
  return LogLevel::warn;
}
std::atomic<LogLevel>& level() {
  static std::atomic<LogLevel> l{fromEnv()};
  return l;
}
void emit(std::string_view msg) {
  std::string line = "[ports] ";
  line += msg;
  line.push_back('\n');
  std::fwrite(line.data(), 1, line.size(), stderr);  // one write per line: no interleaving
}
}  // namespace

void setLogLevel(LogLevel l) { level() = l; }
LogLevel logLevel() { return level(); }
void logWarn(std::string_view msg) {
  if (level() >= LogLevel::warn) emit(msg);
}
void logDebug(std::string_view msg) {
  if (level() >= LogLevel::debug) emit(msg);
}

}  // namespace vtloc::ports
