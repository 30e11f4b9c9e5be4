#include "simulator_settings.h"

#include <cmath>
#include <numbers>

#include "vtloc/geometry/mesh_ops.h"
#include "vtloc/geometry/object_library.h"
#include "vtloc/ports/settings_reader.h"

namespace vtloc::simulator {

namespace {

using ports::ResourceFinder;

geometry::Vector3 vec3(const ports::SettingsReader& r, const std::string& key,
                       const geometry::Vector3& fallback) {
  const auto v = r.finite_numbers(key, {fallback.x(), fallback.y(), fallback.z()});
  return {v[0], v[1], v[2]};
}

// [rgb]: the camera as [camera] gives it (field of view, eye, target) or with explicit
// intrinsics, and the board on the object.
void read_image_settings(const ResourceFinder& rf, SimulatorSettings& s) {
  const auto rgb_rf = rf.findNestedResourceFinder("rgb");
  const ports::SettingsReader rgb(rgb_rf, "rgb");
  ImageSettings& im = s.images;
  im.enabled = rgb_rf.check("enabled") && rgb_rf.getBool("enabled", false);
  sim::ColourCameraConfig& c = im.camera;
  const int width = static_cast<int>(rgb.integer("width", c.intrinsics.width, 1, 4096));
  const int height = static_cast<int>(rgb.integer("height", c.intrinsics.height, 1, 4096));
  const double fov = rgb.positive("fov_deg", 60.0);
  if (fov >= 180) rgb.fail("fov_deg", "must be < 180");
  c.intrinsics = sim::CameraIntrinsics::from_fov(width, height, fov * std::numbers::pi / 180);
  c.intrinsics.fx = rgb.positive("fx", c.intrinsics.fx);
  c.intrinsics.fy = rgb.positive("fy", c.intrinsics.fy);
  c.intrinsics.cx = rgb.finite_numbers("cx", {c.intrinsics.cx})[0];
  c.intrinsics.cy = rgb.finite_numbers("cy", {c.intrinsics.cy})[0];
  const auto eye = vec3(rgb, "eye", s.camera.pose.position);
  const auto target = vec3(rgb, "target", {-0.40, 0.0, -0.07});
  try {
    c.pose = sim::look_at(eye, target);
  } catch (const std::exception& e) {
    rgb.fail("eye", std::string("and target: ") + e.what());
  }
  im.period = rgb.positive("period", im.period);
  c.supersample = static_cast<int>(rgb.integer("supersample", c.supersample, 1, 4));
  c.noise_sigma = rgb.non_negative("noise", 2.0);
  c.ambient = rgb.fraction("ambient", c.ambient);
  const std::string board = rgb_rf.getString("board", "6x4:0.027:0.005");
  im.board = board != "none";
  if (im.board) {
    try {
      im.board_spec = groundtruth::parse_board_spec(board);
    } catch (const std::exception& e) {
      rgb.fail("board", e.what());
    }
    if (rgb_rf.check("board_offset")) {
      im.object_in_board.position = vec3(rgb, "board_offset", geometry::Vector3::Zero());
    } else if (im.enabled) {  // the default sheet must fit the object only when it is drawn
      const geometry::Vector3 size =
          geometry::bounding_box(geometry::resolve_object(s.object)).sizes();
      try {
        im.object_in_board = groundtruth::sheet_to_object(im.board_spec, size);
      } catch (const std::exception& e) {
        rgb.fail("board", std::string(e.what()) + " (set board_offset, or board none)");
      }
    }
  }
}

}  // namespace

SimulatorSettings read_settings(const ResourceFinder& rf) {
  rf.validateKeys({"name", "object", "mass", "seed", "perturbation", "period", "real_time_factor",
                   "fast_step", "control_period", "ground_truth_period", "cloud", "camera", "robot",
                   "world", "rgb"});
  std::vector<std::string> world_keys = {"preset", "errors"};
  const auto& names = sim::world_error_names();
  world_keys.insert(world_keys.end(), names.begin(), names.end());
  rf.validateGroup("world", world_keys);
  rf.validateGroup("robot", {"yaw_offset_deg", "wrist_offset", "command_timeout"});
  rf.validateGroup("cloud", {"mode", "points", "noise", "period", "observer", "occlusion"});
  rf.validateGroup("camera", {"width", "height", "fov_deg", "noise", "outliers", "eye", "target"});
  rf.validateGroup(
      "rgb", {"enabled", "width", "height", "fov_deg", "fx", "fy", "cx", "cy", "eye", "target",
              "period", "supersample", "noise", "ambient", "board", "board_offset"});

  SimulatorSettings s;
  const ports::SettingsReader top(rf);
  s.name = rf.getString("name", s.name);
  if (s.name.empty() || s.name.front() == '/') top.fail("name", "must be a plain port prefix");
  s.object = rf.getString("object", s.object);
  s.mass = top.positive("mass", s.mass);
  s.seed = static_cast<std::uint64_t>(top.integer("seed", 1, 0, INT64_MAX));
  s.perturbation = top.non_negative("perturbation", s.perturbation);
  s.period = top.positive("period", s.period);
  s.real_time_factor = top.non_negative("real_time_factor", s.real_time_factor);
  s.fast_step = top.positive("fast_step", s.fast_step);
  s.control_period = top.positive("control_period", s.control_period);
  s.ground_truth_period = top.positive("ground_truth_period", s.ground_truth_period);

  const auto robot_rf = rf.findNestedResourceFinder("robot");
  const ports::SettingsReader robot(robot_rf, "robot");
  s.encoder_offset.yaw = robot.finite_numbers("yaw_offset_deg", {0.0})[0] * std::numbers::pi / 180;
  s.encoder_offset.wrist = vec3(robot, "wrist_offset", geometry::Vector3::Zero());
  s.command_timeout = robot.positive("command_timeout", s.command_timeout);

  const auto cloud_rf = rf.findNestedResourceFinder("cloud");
  const ports::SettingsReader cloud(cloud_rf, "cloud");
  const std::string mode = cloud.choice("mode", "thesis", {"thesis", "camera", "off"});
  if (mode == "thesis")
    s.cloud_mode = CloudMode::thesis;
  else if (mode == "camera")
    s.cloud_mode = CloudMode::camera;
  else
    s.cloud_mode = CloudMode::off;
  s.thesis.points = static_cast<int>(cloud.integer("points", s.thesis.points, 1, 1000000));
  s.thesis.noise_sigma = cloud.non_negative("noise", s.thesis.noise_sigma);
  s.thesis.period = cloud.positive("period", s.thesis.period);
  s.thesis.observer = vec3(cloud, "observer", s.thesis.observer);
  s.thesis.occlusion_test = cloud_rf.getBool("occlusion", false);
  s.camera_period = s.thesis.period;

  const auto cam_rf = rf.findNestedResourceFinder("camera");
  const ports::SettingsReader cam(cam_rf, "camera");
  const int width = static_cast<int>(cam.integer("width", 160, 1, 4096));
  const int height = static_cast<int>(cam.integer("height", 120, 1, 4096));
  const double fov = cam.positive("fov_deg", 46.4);
  if (fov >= 180) cam.fail("fov_deg", "must be < 180");
  s.camera.intrinsics =
      sim::CameraIntrinsics::from_fov(width, height, fov * std::numbers::pi / 180);
  s.camera.noise_sigma = cam.non_negative("noise", s.camera.noise_sigma);
  s.camera.outlier_fraction = cam.fraction("outliers", 0.0);
  const auto eye = vec3(cam, "eye", {-0.06, -0.034, 0.33});
  const auto target = vec3(cam, "target", {-0.40, 0.0, -0.07});
  try {
    s.camera.pose = sim::look_at(eye, target);
  } catch (const std::exception& e) {
    cam.fail("eye", std::string("and target: ") + e.what());
  }

  read_image_settings(rf, s);

  const auto world_rf = rf.findNestedResourceFinder("world");
  const ports::SettingsReader world(world_rf, "world");
  s.errors = world.choice("preset", "ideal", {"ideal", "robot"}) == "robot"
                 ? sim::WorldErrors::robot()
                 : sim::WorldErrors::ideal();
  if (world_rf.check("errors")) {
    std::vector<sim::ErrorCategory> on;
    const ports::Bottle list = world_rf.findGroup("errors");  // errors encoders skin ...
    for (std::size_t i = 1; i < list.size(); ++i) {
      const std::string name = list.get(i).asString();
      if (name == "none") continue;
      try {
        on.push_back(sim::error_category_from_string(name));
      } catch (const std::exception& e) {
        world.fail("errors", e.what());
      }
    }
    s.errors = sim::WorldErrors::only(on);
  }
  for (const auto& k : sim::world_error_keys()) {
    if (!world_rf.check(k.name)) continue;
    const double value = world.finite_numbers(k.name, {0.0})[0];
    try {
      sim::set_world_error(s.errors, k.name, value);
    } catch (const std::exception& e) {
      world.fail(k.name, e.what());
    }
  }
  try {
    s.errors.validate();
  } catch (const std::exception& e) {
    world.fail("preset", e.what());
  }
  return s;
}

}  // namespace vtloc::simulator
