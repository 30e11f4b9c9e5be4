#include "viewer_settings.h"

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <system_error>

#include "vtloc/ports/output_path.h"
#include "vtloc/ports/settings_reader.h"

namespace vtloc::viewer {

namespace {

using ports::ResourceFinder;

/// The viewer's reads: ports::SettingsReader plus Eigen vectors and colours.
struct Reader : ports::SettingsReader {
  using SettingsReader::SettingsReader;
  geometry::Vector3 vec3(const std::string& key, const geometry::Vector3& fallback) const {
    const auto v = finite_numbers(key, {fallback.x(), fallback.y(), fallback.z()});
    return {v[0], v[1], v[2]};
  }
  geometry::Vector3 color(const std::string& key, const geometry::Vector3& fallback) const {
    const geometry::Vector3 c = vec3(key, fallback);
    for (int i = 0; i < 3; ++i)
      if (!(c[i] >= 0 && c[i] <= 1)) fail(key, "must be 3 numbers in [0, 1] (r g b)");
    return c;
  }
};

void read_camera(const Reader& g, CameraSettings& c) {
  c.auto_frame = g.choice("mode", c.auto_frame ? "auto" : "fixed", {"auto", "fixed"}) == "auto";
  c.follow_time = g.non_negative("follow_time", c.follow_time);
  c.margin = g.in_range("margin", c.margin, 1.0, 10.0);
  c.min_radius = g.positive("min_radius", c.min_radius);
  c.frame_axes = g.finder().getBool("frame_axes", c.frame_axes);
  c.eye = g.vec3("eye", c.eye);
  c.target = g.vec3("target", c.target);
  c.up = g.vec3("up", c.up);
  c.fov_deg = g.in_range("fov_deg", c.fov_deg, 1.0, 170.0);
  c.width = static_cast<int>(g.integer("width", c.width, 16, 4096));
  c.height = static_cast<int>(g.integer("height", c.height, 16, 4096));
  const geometry::Vector3 view = c.target - c.eye;
  if (!(view.norm() > 1e-6)) g.fail("target", "must differ from eye");
  if (!(c.up.norm() > 1e-9) || !(view.normalized().cross(c.up.normalized()).norm() > 1e-6))
    g.fail("up", "must be non-zero and not parallel to target - eye");
}

void read_table(const Reader& g, TableSettings& t) {
  t.show = g.finder().getBool("show", t.show);
  t.centre = g.vec3("centre", t.centre);
  t.length = g.positive("length", t.length);
  t.width = g.positive("width", t.width);
  t.color = g.color("color", t.color);
}

void read_image_camera(const Reader& g, ImageCamera& c) {
  c.width = static_cast<int>(g.integer("width", 640, 1, 8192));
  c.height = static_cast<int>(g.integer("height", 480, 1, 8192));
  const double fov = g.in_range("fov_deg", 60.0, 1.0, 170.0);
  const double f = 0.5 * c.height / std::tan(0.5 * fov * std::numbers::pi / 180.0);
  c.fx = g.positive("fx", f);
  c.fy = g.positive("fy", f);
  c.cx = g.finite_numbers("cx", {0.5 * (c.width - 1)})[0];
  c.cy = g.finite_numbers("cy", {0.5 * (c.height - 1)})[0];
  const geometry::Vector3 eye = g.vec3("eye", {-0.06, -0.034, 0.33});
  const geometry::Vector3 target = g.vec3("target", {-0.40, 0.0, -0.07});
  try {
    c.optical_to_root = look_at_z_up(eye, target);
  } catch (const std::invalid_argument& e) {
    g.fail("target", e.what());
  }
}

void read_style(const Reader& g, StyleSettings& s) {
  s.background = g.color("background", s.background);
  s.estimate_color = g.color("estimate_color", s.estimate_color);
  s.truth_color = g.color("truth_color", s.truth_color);
  s.truth_opacity = g.in_range("truth_opacity", s.truth_opacity, 0.0, 1.0);
  s.truth_edges = g.finder().getBool("truth_edges", s.truth_edges);
  s.cloud_color = g.color("cloud_color", s.cloud_color);
  s.point_size = g.in_range("point_size", s.point_size, 1.0, 50.0);
  s.contact_color = g.color("contact_color", s.contact_color);
  s.contact_radius = g.positive("contact_radius", s.contact_radius);
  s.legend = g.finder().getBool("legend", s.legend);
  s.tracker_color = g.color("tracker_color", s.tracker_color);
  s.hand_color = g.color("hand_color", s.hand_color);
  s.fingertip_radius = g.positive("fingertip_radius", s.fingertip_radius);
  s.axes = g.finder().getBool("axes", s.axes);
  s.axes_length = g.positive("axes_length", s.axes_length);
  s.scale_bar = g.finder().getBool("scale_bar", s.scale_bar);
  s.scale_length = g.positive("scale_length", s.scale_length);
  s.info = g.finder().getBool("info", s.info);
  s.text_color = g.color("text_color", s.text_color);
  s.overlay_line_width =
      static_cast<int>(g.integer("overlay_line_width", s.overlay_line_width, 1, 16));
}

}  // namespace

const std::vector<std::string>& top_level_keys() {
  static const std::vector<std::string> k = {"name",         "mesh",           "mesh_size",
                                             "output_dir",   "period",         "record_dir",
                                             "max_frames",   "max_output_mb",  "max_cloud_points",
                                             "max_contacts", "max_coordinate", "camera",
                                             "table",        "style",          "max_image_mb",
                                             "image_camera"};
  return k;
}
const std::vector<std::string>& camera_keys() {
  static const std::vector<std::string> k = {"mode",    "eye",        "target",    "up",
                                             "fov_deg", "width",      "height",    "follow_time",
                                             "margin",  "min_radius", "frame_axes"};
  return k;
}
const std::vector<std::string>& image_camera_keys() {
  static const std::vector<std::string> k = {"width", "height", "fov_deg", "fx",    "fy",
                                             "cx",    "cy",     "eye",     "target"};
  return k;
}
const std::vector<std::string>& table_keys() {
  static const std::vector<std::string> k = {"show", "centre", "length", "width", "color"};
  return k;
}
const std::vector<std::string>& style_keys() {
  static const std::vector<std::string> k = {
      "background",       "estimate_color", "truth_color",   "truth_opacity",
      "truth_edges",      "cloud_color",    "point_size",    "contact_color",
      "contact_radius",   "legend",         "tracker_color", "hand_color",
      "fingertip_radius", "axes",           "axes_length",   "scale_bar",
      "scale_length",     "info",           "text_color",    "overlay_line_width"};
  return k;
}

ViewerSettings read_settings(const ResourceFinder& rf) {
  rf.validateKeys(top_level_keys());
  rf.validateGroup("camera", camera_keys());
  rf.validateGroup("table", table_keys());
  rf.validateGroup("image_camera", image_camera_keys());
  rf.validateGroup("style", style_keys());

  ViewerSettings s;
  const Reader top(rf);
  s.name = rf.getString("name", s.name);
  while (!s.name.empty() && s.name.front() == '/') s.name.erase(s.name.begin());
  if (s.name.empty() || s.name.find_first_of(" \t\n") != std::string::npos)
    top.fail("name", "must be a non-empty port name without spaces");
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
  s.max_output_mb = top.positive("max_output_mb", s.max_output_mb);
  s.max_image_mb = top.positive("max_image_mb", s.max_image_mb);

  s.output_dir = ports::read_output_dir(top, "output_dir");
  s.record_dir = rf.getString("record_dir", s.record_dir);
  try {
    // The same rule as snapshot names: relative, no '..', inside output_dir.
    (void)ports::resolve_output_path(s.output_dir, s.record_dir + "/frame-000000.png", false);
  } catch (const std::invalid_argument& e) {
    top.fail("record_dir", e.what());
  }

  read_camera(Reader(rf.findNestedResourceFinder("camera"), "camera"), s.camera);
  read_table(Reader(rf.findNestedResourceFinder("table"), "table"), s.table);
  read_image_camera(Reader(rf.findNestedResourceFinder("image_camera"), "image_camera"),
                    s.image_camera);
  read_style(Reader(rf.findNestedResourceFinder("style"), "style"), s.style);
  return s;
}

}  // namespace vtloc::viewer
