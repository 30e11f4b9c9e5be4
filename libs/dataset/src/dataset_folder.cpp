#include "vtloc/dataset/dataset_folder.h"

#include <algorithm>
#include <cstdio>
#include <stdexcept>

namespace vtloc::dataset {

namespace fs = std::filesystem;

fs::path port_folder(const std::string& port) {
  std::string name = port;
  for (char& c : name)
    if (c == ':' || c == '*' || c == '?' || c == '|' || c == '>' || c == '<') c = '_';
  fs::path out;
  std::size_t start = 0;
  while (start <= name.size()) {
    const std::size_t end = std::min(name.find('/', start), name.size());
    const std::string part = name.substr(start, end - start);
    if (!part.empty()) {
      if (part == "." || part == "..")
        throw std::invalid_argument("port name \"" + port + "\" has a '" + part + "' component");
      out /= part;
    }
    start = end + 1;
  }
  if (out.empty()) throw std::invalid_argument("port name \"" + port + "\" names no folder");
  return out;
}

fs::path unused_folder(const fs::path& root, const std::string& name) {
  std::error_code ec;
  fs::path candidate = root / name;
  for (int i = 1; fs::exists(candidate, ec); ++i) {
    char suffix[16];
    std::snprintf(suffix, sizeof suffix, "_%05d", i);
    candidate = root / (name + suffix);
  }
  return candidate;
}

std::vector<fs::path> find_datasets(const fs::path& root) {
  std::vector<fs::path> out;
  auto is_dataset = [](const fs::path& dir) {
    std::error_code ec;
    return fs::is_regular_file(dir / "info.log", ec) && fs::is_regular_file(dir / "data.log", ec);
  };
  if (is_dataset(root)) out.push_back(root);
  std::error_code ec;
  for (fs::recursive_directory_iterator it(root, ec), end; !ec && it != end; it.increment(ec)) {
    if (it->is_directory(ec) && is_dataset(it->path())) out.push_back(it->path());
  }
  std::sort(out.begin(), out.end());
  return out;
}

}  // namespace vtloc::dataset
