#include "ini_read_file.h"

#include <filesystem>
#include <fstream>

#include "vtloc/ports/ini_error.h"

namespace vtloc::ports {

std::string read_config_file(const std::string& path, std::size_t max_bytes) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) {
    throw ConfigError(path, 0, "not a readable regular file");
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ConfigError(path, 0, "cannot open file");
  std::string text;
  char buffer[65536];
  while (in.read(buffer, sizeof buffer) || in.gcount() > 0) {
    text.append(buffer, static_cast<std::size_t>(in.gcount()));
    if (text.size() > max_bytes) {
      throw ConfigError(path, 0, "file larger than " + std::to_string(max_bytes) + " bytes");
    }
  }
  return text;
}

}  // namespace vtloc::ports
