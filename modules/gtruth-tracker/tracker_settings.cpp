#include "tracker_settings.h"

#include <cmath>
#include <numbers>
#include <stdexcept>

#include "vtloc/ports/output_path.h"
#include "vtloc/ports/settings_reader.h"

namespace vtloc::gtruth_tracker {

geometry::Pose offset_from_numbers(const std::vector<double>& v) {
  if (v.size() != 3 && v.size() != 6) {
    throw std::invalid_argument("offset: x y z [phi theta psi] (m, degrees)");
  }
  for (double x : v) {
    if (!std::isfinite(x)) throw std::invalid_argument("offset: numbers must be finite");
  }
  constexpr double deg = std::numbers::pi / 180;
  const geometry::Vector3 p(v[0], v[1], v[2]);
  if (v.size() == 3) return geometry::Pose{p, Eigen::Quaterniond::Identity()};
  return geometry::Pose::from_euler_zyx(p, v[3] * deg, v[4] * deg, v[5] * deg);
}

namespace {

geometry::Vector3 vec3(const ports::SettingsReader& r, const std::string& key,
                       const geometry::Vector3& fallback) {
  const auto v = r.finite_numbers(key, {fallback.x(), fallback.y(), fallback.z()});
  return {v[0], v[1], v[2]};
}

}  // namespace

TrackerSettings read_settings(const ports::ResourceFinder& rf) {
  rf.validateKeys({"name", "output_dir", "start", "camera", "board", "smoothing"});
  rf.validateGroup("camera",
                   {"width", "height", "fov_deg", "fx", "fy", "cx", "cy", "eye", "target"});
  rf.validateGroup("board", {"spec", "offset", "box", "min_markers"});
  rf.validateGroup("smoothing", {"enabled", "position_sigma", "yaw_sigma", "position_acceleration",
                                 "yaw_acceleration", "reset_after"});
  TrackerSettings s;
  const ports::SettingsReader top(rf);
  s.name = top.port_prefix("name", s.name);
  s.output_dir = ports::read_output_dir(top, "output_dir");
  s.start = !rf.check("start") || rf.getBool("start", true);

  // The camera: as vtloc-simulator's [rgb] describes it (field of view or intrinsics, eye and
  // target in the root frame).
  const auto cam_rf = rf.findNestedResourceFinder("camera");
  const ports::SettingsReader cam(cam_rf, "camera");
  groundtruth::CameraModel& c = s.camera;
  c.width = static_cast<int>(cam.integer("width", 640, 1, 8192));
  c.height = static_cast<int>(cam.integer("height", 480, 1, 8192));
  const double fov = cam.positive("fov_deg", 60.0);
  if (fov >= 180) cam.fail("fov_deg", "must be < 180");
  const double f = 0.5 * c.height / std::tan(0.5 * fov * std::numbers::pi / 180);
  c.fx = cam.positive("fx", f);
  c.fy = cam.positive("fy", f);
  c.cx = cam.finite_numbers("cx", {0.5 * (c.width - 1)})[0];
  c.cy = cam.finite_numbers("cy", {0.5 * (c.height - 1)})[0];
  const auto eye = vec3(cam, "eye", {-0.06, -0.034, 0.33});
  const auto target = vec3(cam, "target", {-0.40, 0.0, -0.07});
  try {
    c.pose = geometry::look_at(eye, target);
  } catch (const std::exception& e) {
    cam.fail("eye", std::string("and target: ") + e.what());
  }

  const auto board_rf = rf.findNestedResourceFinder("board");
  const ports::SettingsReader board(board_rf, "board");
  try {
    s.board = groundtruth::parse_board_spec(board_rf.getString("spec", "6x4:0.027:0.005"));
  } catch (const std::exception& e) {
    board.fail("spec", e.what());
  }
  if (board_rf.check("offset")) {
    const ports::Bottle g = board_rf.findGroup("offset");
    std::vector<double> v;
    for (std::size_t i = 1; i < g.size(); ++i) v.push_back(g.get(i).asFloat64());
    try {
      s.object_in_board = offset_from_numbers(v);
    } catch (const std::exception& e) {
      board.fail("offset", e.what());
    }
  } else {
    const auto box = vec3(board, "box", {0.24, 0.17, 0.055});  // the thesis box
    try {
      s.object_in_board = groundtruth::sheet_to_object(s.board, box);
    } catch (const std::exception& e) {
      board.fail("box", std::string(e.what()) + " (or give offset)");
    }
  }
  s.estimate.min_markers = static_cast<int>(board.integer("min_markers", 4, 1, 1000));

  const auto smooth_rf = rf.findNestedResourceFinder("smoothing");
  const ports::SettingsReader smooth(smooth_rf, "smoothing");
  s.smoothing = smooth_rf.check("enabled") && smooth_rf.getBool("enabled", false);
  auto& k = s.smoother;
  k.position_sigma = smooth.positive("position_sigma", k.position_sigma);
  k.yaw_sigma = smooth.positive("yaw_sigma", k.yaw_sigma);
  k.position_acceleration = smooth.positive("position_acceleration", k.position_acceleration);
  k.yaw_acceleration = smooth.positive("yaw_acceleration", k.yaw_acceleration);
  k.reset_after = smooth.positive("reset_after", k.reset_after);
  return s;
}

}  // namespace vtloc::gtruth_tracker
