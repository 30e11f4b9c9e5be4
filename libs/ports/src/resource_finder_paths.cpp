// ResourceFinder's search path (the order is documented in resource_finder.h).
#include <cstdlib>
#include <sstream>

#include "vtloc/ports/resource_finder.h"

namespace vtloc::ports {
namespace {

namespace fs = std::filesystem;

std::string env(const char* name) {
  const char* v = std::getenv(name);
  return v ? v : "";
}

std::vector<fs::path> split_paths(const std::string& list, const std::string& suffix) {
  std::vector<fs::path> out;
  std::stringstream all(list);
  std::string item;
  while (std::getline(all, item, ':')) {
    if (!item.empty()) out.push_back(suffix.empty() ? fs::path(item) : fs::path(item) / suffix);
  }
  return out;
}

fs::path home_dir(const char* yarp_var, const char* xdg_var, const char* home_suffix) {
  if (const std::string v = env(yarp_var); !v.empty()) return v;
  if (const std::string v = env(xdg_var); !v.empty()) return fs::path(v) / "yarp";
  if (const std::string home = env("HOME"); !home.empty()) return fs::path(home) / home_suffix;
  return {};
}

std::vector<fs::path> system_dirs(const char* yarp_var, const char* xdg_var, const char* fallback) {
  if (const std::string v = env(yarp_var); !v.empty()) return split_paths(v, "");
  if (const std::string v = env(xdg_var); !v.empty()) return split_paths(v, "yarp");
  return split_paths(fallback, "");
}

fs::path project_conf_dir() {
  if (const char* v = std::getenv("VTLOC_CONF_DIR")) return v;  // empty disables
  // Set by CMake: an absolute path (__FILE__ is relative to the build directory under ccache's
  // base_dir, which made the project's conf/ depend on the working directory).
  return VTLOC_PROJECT_CONF_DIR;
}

void append_non_empty(std::vector<fs::path>& out, std::vector<fs::path> dirs) {
  for (auto& d : dirs) {
    if (!d.empty()) out.push_back(std::move(d));
  }
}

// Roots holding robots/ and contexts/ (user, sysadmin, installed, project), in order.
std::vector<fs::path> share_roots() {
  std::vector<fs::path> out;
  append_non_empty(out, {home_dir("YARP_DATA_HOME", "XDG_DATA_HOME", ".local/share/yarp")});
  append_non_empty(out, system_dirs("YARP_CONFIG_DIRS", "XDG_CONFIG_DIRS", "/etc/xdg/yarp"));
  append_non_empty(
      out, system_dirs("YARP_DATA_DIRS", "XDG_DATA_DIRS", "/usr/local/share/yarp:/usr/share/yarp"));
  append_non_empty(out, {project_conf_dir()});
  return out;
}

// The roots searched directly (step 5): the user config home comes first.
std::vector<fs::path> plain_roots() {
  std::vector<fs::path> out;
  append_non_empty(out, {home_dir("YARP_CONFIG_HOME", "XDG_CONFIG_HOME", ".config/yarp")});
  append_non_empty(out, share_roots());
  return out;
}

}  // namespace

std::vector<fs::path> ResourceFinder::searchPath() const {
  std::vector<fs::path> out;
  std::error_code ec;
  if (fs::path cwd = fs::current_path(ec); !ec) out.push_back(std::move(cwd));
  if (!config_dir_.empty()) out.push_back(config_dir_);
  const std::vector<fs::path> share = share_roots();
  if (const std::string robot = env("YARP_ROBOT_NAME"); !robot.empty()) {
    for (const auto& r : share) out.push_back(r / "robots" / robot);
  }
  if (!context_.empty()) {
    for (const auto& r : share) out.push_back(r / "contexts" / context_);
  }
  append_non_empty(out, plain_roots());
  return out;
}

namespace {
template <class Accept>
std::string first_match(const std::vector<fs::path>& dirs, std::string_view name, Accept accept) {
  if (name.empty()) return {};
  const fs::path p(name);
  if (p.is_absolute()) return accept(p) ? p.string() : std::string();
  for (const auto& dir : dirs) {
    const fs::path candidate = dir / p;
    if (accept(candidate)) return candidate.lexically_normal().string();
  }
  return {};
}
}  // namespace

std::string ResourceFinder::getHomeContextPath() const {
  const fs::path home = home_dir("YARP_DATA_HOME", "XDG_DATA_HOME", ".local/share/yarp");
  if (context_.empty() || home.empty()) return {};
  return (home / "contexts" / context_).string();
}

std::string find_yarp_file(std::string_view name) {
  return first_match(plain_roots(), name, [](const fs::path& p) {
    std::error_code ec;
    return fs::is_regular_file(p, ec);
  });
}

std::string ResourceFinder::findFile(std::string_view name) const {
  return first_match(searchPath(), name, [](const fs::path& p) {
    std::error_code ec;
    return fs::is_regular_file(p, ec);
  });
}

std::string ResourceFinder::findPath(std::string_view name) const {
  return first_match(searchPath(), name, [](const fs::path& p) {
    std::error_code ec;
    return fs::is_directory(p, ec);
  });
}

}  // namespace vtloc::ports
