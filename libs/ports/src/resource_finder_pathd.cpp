#include "resource_finder_pathd.h"

#include <algorithm>
#include <string>

#include "ini_read_file.h"
#include "vtloc/ports/ini_error.h"
#include "vtloc/ports/ini_parser.h"

namespace vtloc::ports {
namespace {

namespace fs = std::filesystem;

fs::path first_path_d(const std::vector<fs::path>& data_dirs) {
  for (const auto& d : data_dirs) {
    const fs::path candidate = d / "config" / "path.d";
    std::error_code ec;
    if (fs::exists(candidate, ec)) return candidate;
  }
  return {};
}

// The *.ini files of `dir` joined as YARP's Property reads a directory: sorted by name, each
// followed by "[]" so a group never runs into the next file. A plain file is read as it is.
std::string joined_ini_text(const fs::path& dir, std::size_t max_bytes) {
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) return read_config_file(dir.string(), max_bytes);
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(dir, ec)) {
    const std::string name = e.path().filename().string();
    if (name.size() >= 4 && name.ends_with(".ini")) names.push_back(name);
  }
  std::sort(names.begin(), names.end());
  std::string text;
  for (const auto& name : names) {
    try {
      text += read_config_file((dir / name).string(), max_bytes);
    } catch (const ConfigError&) {
      // unreadable (or a directory): contributes nothing, as in YARP
    }
    text += "\n[]\n";
  }
  return text;
}

}  // namespace

std::vector<fs::path> path_d_roots(const std::vector<fs::path>& data_dirs) {
  const fs::path dir = first_path_d(data_dirs);
  if (dir.empty()) return {};
  IniParseOptions options;
  options.warn = [](const std::string&) {};  // read at every lookup: stay quiet
  IniProperty config;
  try {
    // Named after the directory, so $CONFIG_PATH is its parent, as in YARP.
    config =
        parse_ini_text(joined_ini_text(dir, options.limits.max_file_bytes), dir.string(), options);
  } catch (const ConfigError&) {
    return {};
  }
  std::vector<fs::path> out;
  const IniEntry* search = config.lookup("search");
  if (search == nullptr || search->group) return out;
  for (std::size_t i = 0; i < search->values.size(); ++i) {
    const IniEntry* bundle = config.lookup(search->values.get(i).asString());
    if (bundle == nullptr || !bundle->group) continue;
    const IniEntry* paths = bundle->group->lookup("path");
    if (paths == nullptr || paths->group) continue;
    for (std::size_t j = 0; j < paths->values.size(); ++j) {
      // YARP takes asString(): a non-string value is "", which names no root.
      if (const std::string p = paths->values.get(j).asString(); !p.empty()) out.emplace_back(p);
    }
  }
  return out;
}

}  // namespace vtloc::ports
