#pragma once
// YARP's .ini format (reference §6, Property::fromConfig), parsed into an IniProperty.
//
//  * `key v1 v2 ...`: the values are YARP Bottle text (numbers, "quoted strings", (lists),
//    {blobs}, [vocabs]); `key = v` and `key=v` drop the '='. A repeated key: the latest wins.
//  * A logical line continues onto the next physical line while ( or { or a quote is open.
//  * Comments: `//` outside quotes; `#` at the start of a line or after a blank. `;` is not one.
//  * `$VAR`, `${VAR}`, `$(VAR)`: the environment, then CONFIG_PATH (the file's directory),
//    then keys already defined (current group, then top level). Undefined is an error.
//    `\$` is a literal dollar.
//  * `[GROUP]` starts a group (a repeated one merges into the first); `[TYPE NAME]` starts
//    group NAME and appends NAME to the top-level list TYPE.
//  * `[include FILE]` merges FILE at the top level, `[include SECTION FILE]` into group
//    SECTION, `[include TYPE SECTION FILE]` also appends SECTION to TYPE, `[import CONTEXT FILE]`
//    is `[include FILE]` with FILE looked up in CONTEXT. Lines after an include go to the top
//    level until the next [GROUP]. FILE is looked up next to the including file, then through
//    IniParseOptions::resolve (the ResourceFinder search path).
// Errors throw ConfigError "<file>:<line>: <problem>".

#include <cstddef>
#include <filesystem>
#include <functional>
#include <string>
#include <string_view>

#include "vtloc/ports/ini_property.h"

namespace vtloc::ports {

struct IniLimits {
  std::size_t max_file_bytes = 4u << 20;   // one file
  std::size_t max_line_bytes = 64u << 10;  // one logical line
  std::size_t max_depth = 32;              // nesting of ( and {
  int max_include_depth = 8;               // include chains (also stops include cycles)
};

struct IniParseOptions {
  IniLimits limits;
  // Finds a file named in [include]/[import] (context is "" for include); "" = not found.
  std::function<std::string(const std::string& context, const std::string& name)> resolve;
};

IniProperty parse_ini_text(std::string_view text, const std::string& file,
                           const IniParseOptions& options = {});
IniProperty parse_ini_file(const std::filesystem::path& file, const IniParseOptions& options = {});

}  // namespace vtloc::ports
