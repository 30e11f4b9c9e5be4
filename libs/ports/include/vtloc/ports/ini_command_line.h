#pragma once
// Command-line options as YARP reads them (Property::fromCommand), into an IniProperty:
//  * `--key v1 v2 ...` runs until the next argument starting with `--`; `--key=v` also works.
//  * a bare `--flag` is present with no value (check() is true, find() is null);
//  * `--GROUP::key v` writes key into group GROUP (`--a::b::k` nests);
//  * each argument is Bottle text (`7` is an int, `(1 2 3)` a list) unless it contains blanks
//    and does not start with ( { " [ : then the shell grouped it and it is one string.
// A word before the first --option, or an empty option name, throws ConfigError.

#include <string>
#include <vector>

#include "vtloc/ports/ini_property.h"

namespace vtloc::ports {

inline constexpr const char* kCommandLineOrigin = "<command line>";

// `args` excludes the program name.
IniProperty parse_command_line(const std::vector<std::string>& args);

}  // namespace vtloc::ports
