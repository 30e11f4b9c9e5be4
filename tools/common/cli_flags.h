#pragma once
// Flag splitting of the command-line tools: "--flag=value", or "--flag value" for the flags
// that take a value.
#include <algorithm>
#include <stdexcept>
#include <string>
#include <vector>

namespace vtloc::cli {

struct FlagValue {
  std::string flag;
  std::string value;  // empty for a flag without one
};

/// The flag at argv[i] with its value; advances i past a separate value. Throws
/// std::invalid_argument when a flag of `valued` ends the command line.
inline FlagValue next_flag(int argc, char** argv, int& i, const std::vector<std::string>& valued) {
  FlagValue f{argv[i], ""};
  if (const auto eq = f.flag.find('='); eq != std::string::npos && f.flag.rfind("--", 0) == 0) {
    f.value = f.flag.substr(eq + 1);
    f.flag = f.flag.substr(0, eq);
  } else if (std::find(valued.begin(), valued.end(), f.flag) != valued.end()) {
    if (i + 1 >= argc) throw std::invalid_argument(f.flag + " needs a value");
    f.value = argv[++i];
  }
  return f;
}

}  // namespace vtloc::cli
