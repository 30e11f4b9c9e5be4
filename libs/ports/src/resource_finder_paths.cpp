// ResourceFinder's search path (the order is documented in resource_finder.h).
#include <cstdlib>
#include <sstream>

#include "resource_finder_pathd.h"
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

// The roots of every step (robots/, contexts/, then the roots themselves), in YARP's order:
// user config home, user data home, sysadmin, installed, path.d; then the project's conf/.
std::vector<fs::path> search_roots() {
  std::vector<fs::path> out;
  append_non_empty(out, {home_dir("YARP_CONFIG_HOME", "XDG_CONFIG_HOME", ".config/yarp")});
  append_non_empty(out, {home_dir("YARP_DATA_HOME", "XDG_DATA_HOME", ".local/share/yarp")});
  append_non_empty(out, system_dirs("YARP_CONFIG_DIRS", "XDG_CONFIG_DIRS", "/etc/xdg/yarp"));
  std::vector<fs::path> installed =
      system_dirs("YARP_DATA_DIRS", "XDG_DATA_DIRS", "/usr/local/share/yarp:/usr/share/yarp");
  append_non_empty(out, installed);
  append_non_empty(out, path_d_roots(installed));  // path.d is looked up in the installed dirs
  append_non_empty(out, {project_conf_dir()});
  return out;
}

// YARP searches robots/default when YARP_ROBOT_NAME is unset (set but empty: robots/ itself).
std::string robot_name() {
  const char* v = std::getenv("YARP_ROBOT_NAME");
  return v ? v : "default";
}

}  // namespace

std::vector<fs::path> ResourceFinder::searchPath() const {
  std::vector<fs::path> out;
  std::error_code ec;
  if (fs::path cwd = fs::current_path(ec); !ec) out.push_back(std::move(cwd));
  // Near the main config file only when that was found in the working directory.
  if (use_near_main_ && !config_dir_.empty()) out.push_back(config_dir_);
  const std::vector<fs::path> roots = search_roots();
  const std::string robot = robot_name();
  for (const auto& r : roots) out.push_back(r / "robots" / robot);
  // A main config file found in the working directory means the module runs from its own
  // directory: YARP then ignores the context.
  if (!use_near_main_ && !context_.empty()) {
    for (const auto& r : roots) out.push_back(r / "contexts" / context_);
  }
  out.insert(out.end(), roots.begin(), roots.end());
  return out;
}

std::string ResourceFinder::find_main_file(const std::string& name) {
  const std::string found = findFile(name);
  if (found.empty()) return found;
  // YARP's first check is <cwd>/name, which an absolute name passes as itself.
  const fs::path p(name);
  std::error_code ec;
  if (p.is_absolute() || found == (fs::current_path(ec) / p).lexically_normal().string()) {
    use_near_main_ = true;
  }
  return found;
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
  if (use_near_main_) return config_dir_;  // as YARP: the module's files stay next to it
  const fs::path home = home_dir("YARP_DATA_HOME", "XDG_DATA_HOME", ".local/share/yarp");
  if (context_.empty() || home.empty()) return {};
  return (home / "contexts" / context_).string();
}

std::string find_yarp_file(std::string_view name) {
  return first_match(search_roots(), name, [](const fs::path& p) {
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
