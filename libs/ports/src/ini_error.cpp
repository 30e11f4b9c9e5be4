#include "vtloc/ports/ini_error.h"

namespace vtloc::ports {

// Built with append() only: GCC 12 at -O3 reports a false -Wrestrict on `"lit" + string`.
std::string ConfigError::format(const std::string& file, int line, const std::string& problem) {
  std::string out = file.empty() ? std::string("<config>") : file;
  if (line > 0) {
    out.append(":");
    out.append(std::to_string(line));
  }
  out.append(": ");
  out.append(problem);
  return out;
}

}  // namespace vtloc::ports
