#pragma once
// The logical lines of a .ini text as YARP 3.12.3's Property::fromConfig reads them (learnt from
// Property.cpp, InputStream::readLine and BottleImpl::isComplete):
//  * '\r' and NUL are dropped; an odd run of backslashes before a newline continues the line
//    (the last backslash and the newline go), any other backslash stays;
//  * while a quote, '(' or '{' is open (or a stray ')' or '}' left the count below zero), the
//    next physical line is appended WITHOUT a separator ("(1 2" + "3 4)" is "(1 23 4)"); at the
//    end of the text an unfinished line is taken as it is;
//  * comments are cut after the join: `//` outside quotes, `#` at the start or after a blank.

#include <functional>
#include <string>
#include <string_view>
#include <vector>

#include "vtloc/ports/ini_parser.h"

namespace vtloc::ports {

struct IniLine {
  int line = 0;  // the physical line where it starts (1-based)
  std::string text;
};

// `warn(line, message)` hears of YARP's traps: a join that glued two words, a line left open
// at the end of the text. Throws ConfigError only for IniLimits::max_line_bytes.
std::vector<IniLine> ini_logical_lines(std::string_view text, const std::string& file,
                                       const IniLimits& limits,
                                       const std::function<void(int, const std::string&)>& warn);

}  // namespace vtloc::ports
