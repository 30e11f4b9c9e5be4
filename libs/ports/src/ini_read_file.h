#pragma once
// Reads a whole configuration file (.ini, application XML) under a size limit.

#include <cstddef>
#include <string>

namespace vtloc::ports {

// The bytes of `path`; ConfigError when it is not a regular file, cannot be read, or is larger
// than max_bytes (detected while reading, so a huge file is never held in memory).
std::string read_config_file(const std::string& path, std::size_t max_bytes);

}  // namespace vtloc::ports
