#include "viewer_settings.h"

#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <system_error>

#include "output_path.h"
#include "vtloc/ports/ini_error.h"

namespace vtloc::viewer {

namespace {

using ports::ResourceFinder;

/// ConfigError "<file>:<line>: [group] key <problem>", where the key was written.
[[noreturn]] void bad(const ResourceFinder& rf, const std::string& group, const std::string& key,
                      const std::string& problem) {
  std::string file = rf.configFile().empty() ? "<command line>" : rf.configFile();
  int line = 0;
  if (const ports::IniEntry* e = rf.property().lookup(key)) {
    file = e->origin.file;
    line = e->origin.line;
  }
  const std::string where = group.empty() ? key : "[" + group + "] " + key;
  throw ports::ConfigError(file, line, where + " " + problem);
}

std::string num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", v);
  return buf;
}

/// Typed, range-checked reads from one group (or the top level, group "").
struct Reader {
  const ResourceFinder& rf;
  std::string group;

  double positive(const std::string& key, double fallback) const {
    const double v = rf.getDouble(key, fallback);
    if (!(v > 0) || !std::isfinite(v)) bad(rf, group, key, "must be > 0, got " + num(v));
    return v;
  }
  double non_negative(const std::string& key, double fallback) const {
    const double v = rf.getDouble(key, fallback);
    if (!(v >= 0) || !std::isfinite(v)) bad(rf, group, key, "must be >= 0, got " + num(v));
    return v;
  }
  double in_range(const std::string& key, double fallback, double lo, double hi) const {
    const double v = rf.getDouble(key, fallback);
    if (!(v >= lo && v <= hi)) {
      bad(rf, group, key, "must be in [" + num(lo) + ", " + num(hi) + "], got " + num(v));
    }
    return v;
  }
  std::int64_t integer(const std::string& key, std::int64_t fallback, std::int64_t lo,
                       std::int64_t hi) const {
    const std::int64_t v = rf.getInt(key, fallback);
    if (v < lo || v > hi) {
      bad(rf, group, key,
          "must be in [" + std::to_string(lo) + ", " + std::to_string(hi) + "], got " +
              std::to_string(v));
    }
    return v;
  }
  geometry::Vector3 vec3(const std::string& key, const geometry::Vector3& fallback) const {
    const auto v = rf.getDoubles(key, {fallback.x(), fallback.y(), fallback.z()}, 3);
    for (double x : v)
      if (!std::isfinite(x)) bad(rf, group, key, "must be 3 finite numbers");
    return {v[0], v[1], v[2]};
  }
  geometry::Vector3 color(const std::string& key, const geometry::Vector3& fallback) const {
    const geometry::Vector3 c = vec3(key, fallback);
    for (int i = 0; i < 3; ++i)
      if (!(c[i] >= 0 && c[i] <= 1)) bad(rf, group, key, "must be 3 numbers in [0, 1] (r g b)");
    return c;
  }
};

void read_camera(const Reader& g, CameraSettings& c) {
  c.eye = g.vec3("eye", c.eye);
  c.target = g.vec3("target", c.target);
  c.up = g.vec3("up", c.up);
  c.fov_deg = g.in_range("fov_deg", c.fov_deg, 1.0, 170.0);
  c.width = static_cast<int>(g.integer("width", c.width, 16, 4096));
  c.height = static_cast<int>(g.integer("height", c.height, 16, 4096));
  const geometry::Vector3 view = c.target - c.eye;
  if (!(view.norm() > 1e-6)) bad(g.rf, g.group, "target", "must differ from eye");
  if (!(c.up.norm() > 1e-9) || !(view.normalized().cross(c.up.normalized()).norm() > 1e-6))
    bad(g.rf, g.group, "up", "must be non-zero and not parallel to target - eye");
}

void read_style(const Reader& g, StyleSettings& s) {
  s.background = g.color("background", s.background);
  s.estimate_color = g.color("estimate_color", s.estimate_color);
  s.truth_color = g.color("truth_color", s.truth_color);
  s.truth_opacity = g.in_range("truth_opacity", s.truth_opacity, 0.0, 1.0);
  s.truth_edges = g.rf.getBool("truth_edges", s.truth_edges);
  s.cloud_color = g.color("cloud_color", s.cloud_color);
  s.point_size = g.in_range("point_size", s.point_size, 1.0, 50.0);
  s.contact_color = g.color("contact_color", s.contact_color);
  s.contact_radius = g.positive("contact_radius", s.contact_radius);
  s.legend = g.rf.getBool("legend", s.legend);
}

}  // namespace

const std::vector<std::string>& top_level_keys() {
  static const std::vector<std::string> k = {
      "name",         "mesh",           "mesh_size",  "output_dir",
      "period",       "record_dir",     "max_frames", "max_cloud_points",
      "max_contacts", "max_coordinate", "camera",     "style"};
  return k;
}
const std::vector<std::string>& camera_keys() {
  static const std::vector<std::string> k = {"eye", "target", "up", "fov_deg", "width", "height"};
  return k;
}
const std::vector<std::string>& style_keys() {
  static const std::vector<std::string> k = {
      "background",  "estimate_color", "truth_color",   "truth_opacity",  "truth_edges",
      "cloud_color", "point_size",     "contact_color", "contact_radius", "legend"};
  return k;
}

ViewerSettings read_settings(const ResourceFinder& rf) {
  rf.validateKeys(top_level_keys());
  rf.validateGroup("camera", camera_keys());
  rf.validateGroup("style", style_keys());

  ViewerSettings s;
  const Reader top{rf, ""};
  s.name = rf.getString("name", s.name);
  while (!s.name.empty() && s.name.front() == '/') s.name.erase(s.name.begin());
  if (s.name.empty() || s.name.find_first_of(" \t\n") != std::string::npos)
    bad(rf, "", "name", "must be a non-empty port name without spaces");
  s.mesh = rf.getString("mesh", s.mesh);
  if (rf.check("mesh_size")) s.mesh_size = top.positive("mesh_size", 1.0);
  s.period = top.non_negative("period", s.period);
  s.max_frames = static_cast<std::size_t>(
      top.integer("max_frames", static_cast<std::int64_t>(s.max_frames), 1, 100000000));
  s.max_cloud_points = static_cast<std::size_t>(
      top.integer("max_cloud_points", static_cast<std::int64_t>(s.max_cloud_points), 1, 4000000));
  s.max_contacts = static_cast<std::size_t>(
      top.integer("max_contacts", static_cast<std::int64_t>(s.max_contacts), 1, 10000));
  s.max_coordinate = top.positive("max_coordinate", s.max_coordinate);

  const std::string dir = rf.getString("output_dir", ".");
  if (dir.empty()) bad(rf, "", "output_dir", "must not be empty");
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  const std::filesystem::path canonical = std::filesystem::canonical(dir, ec);
  if (ec || !std::filesystem::is_directory(canonical))
    bad(rf, "", "output_dir",
        "'" + dir + "' is not a usable directory" + (ec ? ": " + ec.message() : std::string()));
  s.output_dir = canonical;
  s.record_dir = rf.getString("record_dir", s.record_dir);
  try {
    // The same rule as snapshot names: relative, no '..', inside output_dir.
    (void)resolve_output_path(s.output_dir, s.record_dir + "/frame-000000.png", false);
  } catch (const std::invalid_argument& e) {
    bad(rf, "", "record_dir", e.what());
  }

  read_camera(Reader{rf.findNestedResourceFinder("camera"), "camera"}, s.camera);
  read_style(Reader{rf.findNestedResourceFinder("style"), "style"}, s.style);
  return s;
}

}  // namespace vtloc::viewer
