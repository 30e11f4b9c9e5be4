#pragma once
// Command-line options as YARP reads them (Property::fromCommand), into an IniProperty:
//  * `--key v1 v2 ...` runs until the next argument starting with `--`. As in YARP,
//    `--key=v` is the option "key=v" with no value (warned);
//  * a bare `--flag` is present with no value (check() is true, find() is null);
//  * `--GROUP::key v` writes key into group GROUP (`--a::b::k` nests);
//  * each argument is Bottle text (`7` is an int, `(1 2 3)` a list) unless it contains blanks
//    and does not start with ( { " [ : then the shell grouped it and it is one string.
// As in YARP (checked against 3.12.3), the words before the first --option and after a bare
// `--` are ignored (warned); an empty group or key name in `--a::` throws ConfigError.

#include <functional>
#include <string>
#include <vector>

#include "vtloc/ports/ini_property.h"

namespace vtloc::ports {

inline constexpr const char* kCommandLineOrigin = "<command line>";

// `args` excludes the program name.
// `warn` hears each warning (a complete line); unset: ports_log().warn.
IniProperty parse_command_line(const std::vector<std::string>& args,
                               const std::function<void(const std::string&)>& warn = {});

}  // namespace vtloc::ports
