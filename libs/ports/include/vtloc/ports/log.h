#pragma once
// Port-layer log lines on stderr ("[ports] ..."); $VTLOC_PORTS_LOG=quiet|warn|debug (default warn).

#include <string_view>

namespace vtloc::ports {

enum class LogLevel { quiet = 0, warn = 1, debug = 2 };
void set_log_level(LogLevel l);
LogLevel log_level();
void log_warn(std::string_view msg);
void log_debug(std::string_view msg);

}  // namespace vtloc::ports
