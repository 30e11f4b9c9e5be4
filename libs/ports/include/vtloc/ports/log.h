#pragma once
// Port-layer log lines on stderr ("[ports] ..."); $VTLOC_PORTS_LOG=quiet|warn|debug (default warn).

#include <string_view>

namespace vtloc::ports {

enum class LogLevel { quiet = 0, warn = 1, debug = 2 };
void setLogLevel(LogLevel l);
LogLevel logLevel();
void logWarn(std::string_view msg);
void logDebug(std::string_view msg);

}  // namespace vtloc::ports
