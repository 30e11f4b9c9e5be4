#include "simulator_settings.h"

#include <cmath>
#include <numbers>

#include "vtloc/ports/ini_error.h"

namespace vtloc::simulator {

namespace {

using ports::ResourceFinder;

// ConfigError located where the key was written (its file and line, or the command line).
[[noreturn]] void bad(const ResourceFinder& rf, const std::string& where, const std::string& key,
                      const std::string& problem) {
  std::string file = rf.configFile().empty() ? "<command line>" : rf.configFile();
  int line = 0;
  if (const ports::IniEntry* e = rf.property().lookup(key)) {
    file = e->origin.file;
    line = e->origin.line;
  }
  throw ports::ConfigError(file, line, where + key + " " + problem);
}

// Typed, range-checked reads from one group (or the top level).
struct Reader {
  const ResourceFinder& rf;
  std::string where;  // "" or "[group] "

  double positive(const std::string& key, double fallback) const {
    const double v = rf.getDouble(key, fallback);
    if (!(v > 0) || !std::isfinite(v)) bad(rf, where, key, "must be > 0");
    return v;
  }
  double non_negative(const std::string& key, double fallback) const {
    const double v = rf.getDouble(key, fallback);
    if (!(v >= 0) || !std::isfinite(v)) bad(rf, where, key, "must be >= 0");
    return v;
  }
  std::int64_t integer(const std::string& key, std::int64_t fallback, std::int64_t lo,
                       std::int64_t hi) const {
    const std::int64_t v = rf.getInt(key, fallback);
    if (v < lo || v > hi)
      bad(rf, where, key, "must be in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
    return v;
  }
  geometry::Vector3 vec3(const std::string& key, const geometry::Vector3& fallback) const {
    const auto v = rf.getDoubles(key, {fallback.x(), fallback.y(), fallback.z()}, 3);
    for (double x : v)
      if (!std::isfinite(x)) bad(rf, where, key, "must be 3 finite numbers");
    return {v[0], v[1], v[2]};
  }
};

}  // namespace

SimulatorSettings read_settings(const ResourceFinder& rf) {
  rf.validateKeys({"name", "object", "mass", "seed", "period", "real_time_factor", "fast_step",
                   "control_period", "ground_truth_period", "localize_duration", "cloud",
                   "camera"});
  rf.validateGroup("cloud", {"mode", "points", "noise", "period", "observer", "occlusion"});
  rf.validateGroup("camera", {"width", "height", "fov_deg", "noise", "outliers", "eye", "target"});

  SimulatorSettings s;
  const Reader top{rf, ""};
  s.name = rf.getString("name", s.name);
  if (s.name.empty() || s.name.front() == '/') bad(rf, "", "name", "must be a plain port prefix");
  s.object = rf.getString("object", s.object);
  s.mass = top.positive("mass", s.mass);
  s.seed = static_cast<std::uint64_t>(top.integer("seed", 1, 0, INT64_MAX));
  s.period = top.positive("period", s.period);
  s.real_time_factor = top.non_negative("real_time_factor", s.real_time_factor);
  s.fast_step = top.positive("fast_step", s.fast_step);
  s.control_period = top.positive("control_period", s.control_period);
  s.ground_truth_period = top.positive("ground_truth_period", s.ground_truth_period);
  s.localize_duration = top.positive("localize_duration", s.localize_duration);

  const auto cloud_rf = rf.findNestedResourceFinder("cloud");
  const Reader cloud{cloud_rf, "[cloud] "};
  const std::string mode = cloud_rf.getString("mode", "thesis");
  if (mode == "thesis")
    s.cloud_mode = CloudMode::thesis;
  else if (mode == "camera")
    s.cloud_mode = CloudMode::camera;
  else if (mode == "off")
    s.cloud_mode = CloudMode::off;
  else
    bad(cloud_rf, "[cloud] ", "mode", "must be thesis, camera or off, got '" + mode + "'");
  s.thesis.points = static_cast<int>(cloud.integer("points", s.thesis.points, 1, 1000000));
  s.thesis.noise_sigma = cloud.non_negative("noise", s.thesis.noise_sigma);
  s.thesis.period = cloud.positive("period", s.thesis.period);
  s.thesis.observer = cloud.vec3("observer", s.thesis.observer);
  s.thesis.occlusion_test = cloud_rf.getBool("occlusion", false);
  s.camera_period = s.thesis.period;

  const auto cam_rf = rf.findNestedResourceFinder("camera");
  const Reader cam{cam_rf, "[camera] "};
  const int width = static_cast<int>(cam.integer("width", 160, 1, 4096));
  const int height = static_cast<int>(cam.integer("height", 120, 1, 4096));
  const double fov = cam.positive("fov_deg", 46.4);
  if (fov >= 180) bad(cam_rf, "[camera] ", "fov_deg", "must be < 180");
  s.camera.intrinsics =
      sim::CameraIntrinsics::from_fov(width, height, fov * std::numbers::pi / 180);
  s.camera.noise_sigma = cam.non_negative("noise", s.camera.noise_sigma);
  s.camera.outlier_fraction = cam.non_negative("outliers", 0.0);
  if (s.camera.outlier_fraction > 1) bad(cam_rf, "[camera] ", "outliers", "must be in [0, 1]");
  const auto eye = cam.vec3("eye", {-0.06, -0.034, 0.33});
  const auto target = cam.vec3("target", {-0.40, 0.0, -0.07});
  try {
    s.camera.pose = sim::look_at(eye, target);
  } catch (const std::exception& e) {
    bad(cam_rf, "[camera] ", "eye", std::string("and target: ") + e.what());
  }
  return s;
}

}  // namespace vtloc::simulator
