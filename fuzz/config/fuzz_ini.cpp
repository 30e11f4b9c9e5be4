// libFuzzer target: the .ini parser and the command-line parser must either succeed or throw
// ConfigError on any input; any other exception, crash, leak or UB is a finding.
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "vtloc/ports/ini_command_line.h"
#include "vtloc/ports/ini_error.h"
#include "vtloc/ports/ini_parser.h"

namespace vp = vtloc::ports;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  vp::IniParseOptions options;
  options.limits.max_include_depth = 0;  // never read files the input names
  try {
    const vp::IniProperty p = vp::parse_ini_text(text, "fuzz.ini", options);
    const std::string printed = p.to_bottle().toString();
    (void)printed;
  } catch (const vp::ConfigError&) {
  }
  // The same bytes as a command line, one argument per line.
  std::vector<std::string> args;
  std::size_t start = 0;
  for (std::size_t i = 0; i <= text.size(); ++i) {
    if (i == text.size() || text[i] == '\n') {
      args.emplace_back(text.substr(start, i - start));
      start = i + 1;
    }
  }
  try {
    const vp::IniProperty p = vp::parse_command_line(args);
    (void)p.to_bottle().toString();
  } catch (const vp::ConfigError&) {
  }
  return 0;
}
