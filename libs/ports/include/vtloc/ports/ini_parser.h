#pragma once
// YARP's .ini format (reference §6), parsed into an IniProperty with the meaning YARP 3.12.3's
// Property::fromConfig gives it (checked against a real YARP build: tests/ports_config/
// ini_yarp_golden_test.cpp). Where YARP's reading is a trap, vtloc reads the same and warns
// (one log line, "<file>:<line>: ..."), so a lab's existing files load and mean the same:
//
//  * `key v1 v2 ...`: the whole line is YARP Bottle text (3.x rules), its first item the key.
//    `key = v` drops the '='; `k=v` is the key "k=v" with no value and `k =v` has the value
//    "=v" (warned). A repeated top-level key: the latest wins; repeated inside a group (a
//    repeated [GROUP] merges into the first): the first wins (warned), as findGroup finds it.
//  * A logical line continues while a quote, ( or { is open or a stray ) or } is unmatched;
//    the next line is appended WITHOUT a separator (warned when that glues two words); a line
//    still open at the end takes the rest of the text (warned). A line ending in a backslash
//    continues too. Text YARP's Bottle parser drops (an unterminated string or list, a stray
//    ')') is dropped (warned).
//  * Comments, cut after the join: `//` outside quotes; `#` at the start or after a blank.
//    `;` is not one.
//  * `$VAR`, `${VAR}`, `$(VAR)`: the environment, then CONFIG_PATH (the file's directory),
//    then the top-level keys read so far; undefined expands to nothing and a lone `$` is
//    dropped (both warned). `\$` stays, for the Bottle parser, and reads as a dollar.
//  * Headers only in column 0 (an indented `[g]` is a key line); text after the first ']' is
//    ignored (warned). `[GROUP]` starts a group; `[TYPE NAME]` starts group NAME and appends
//    NAME to the top-level list TYPE; a header of one or 3+ words with blanks names a group by
//    its whole text (warned); `[]` returns to the top level.
//  * `[include FILE]` merges FILE at the top level, `[include SECTION FILE]` into group
//    SECTION, `[include TYPE SECTION FILE]` also appends SECTION to TYPE, `[import CONTEXT FILE]`
//    is `[include FILE]` with FILE looked up in CONTEXT. Lines after an include go to the top
//    level until the next [GROUP]. FILE is looked up next to the including file, then through
//    IniParseOptions::resolve (the ResourceFinder search path).
// Errors (limits, a missing include, a group named like a key) throw ConfigError
// "<file>:<line>: <problem>".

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
  // Hears each warning (a complete line); unset: ports_log().warn.
  std::function<void(const std::string& message)> warn;
};

IniProperty parse_ini_text(std::string_view text, const std::string& file,
                           const IniParseOptions& options = {});
IniProperty parse_ini_file(const std::filesystem::path& file, const IniParseOptions& options = {});

}  // namespace vtloc::ports
