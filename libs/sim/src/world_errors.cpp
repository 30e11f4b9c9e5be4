#include "vtloc/sim/world_errors.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>
#include <stdexcept>

namespace vtloc::sim {

namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

/// The robot preset's value of every key (conf/README.md cites the sources).
WorldErrors robot_values() {
  WorldErrors e;
  // A 12-bit absolute joint encoder (iCub's AEA: 2π/4096 rad) on a 0.3 m lever, per wrist
  // coordinate; ±1 count of jitter; the velocity 2 % off (a transmission ratio's tolerance);
  // 20 ms from joint to message (a 10 ms control board period plus a 10 ms loop).
  e.encoders.position_step = 2.0 * std::numbers::pi / 4096.0 * 0.3;
  e.encoders.yaw_step = 2.0 * std::numbers::pi / 4096.0;
  e.encoders.position_noise = 0.5 * e.encoders.position_step;
  e.encoders.yaw_noise = 0.5 * e.encoders.yaw_step;
  e.encoders.velocity_scale_error = 0.02;
  e.encoders.delay = 0.02;
  // A Cartesian controller's trajectory lag and a wandering few-mm tracking error.
  e.controller_lag = 0.1;
  e.controller_tracking_error = 0.001;
  e.controller_error_time = 0.5;
  // Cardboard on a wooden or laminate table, silicone fingertips on cardboard.
  e.table_friction_min = 0.2;
  e.table_friction_max = 0.5;
  e.table_friction_variation = 0.2;
  e.table_friction_length = 0.05;
  e.static_friction_ratio = 1.3;
  e.stick_speed = 0.002;
  e.finger_friction_min = 0.4;
  e.finger_friction_max = 0.8;
  // iCub's fingertip: 12 taxels on about half of a 7 mm tip (pitch ≈ 5 mm).
  e.skin_taxel_pitch = 0.005;
  e.skin_noise = 0.0005;
  e.skin_miss = 0.05;
  e.skin_spurious = 0.01;
  e.skin_force_threshold = 0.2;
  // Nguyen, Izadi and Lovell (2012), Kinect: σ_z = 1.2 mm + 1.9 mm/m² (z − 0.4 m)², σ_L =
  // 0.8 px; Khoshelham and Elberink (2012): disparity in 1/8 px at f = 580 px, b = 7.5 cm gives
  // steps of 2.87e-3 z² m; ~3 frames at 30 Hz of latency.
  e.camera_model = true;
  e.camera_axial_noise_base = 0.0012;
  e.camera_axial_noise_quadratic = 0.0019;
  e.camera_axial_noise_reference = 0.4;
  e.camera_lateral_noise_px = 0.8;
  e.camera_depth_step = 0.125 / (580.0 * 0.075);
  e.camera_flying_pixels = 0.5;
  e.camera_edge_jump = 0.02;
  e.camera_holes = 0.02;
  e.camera_latency = 0.1;
  // An extrinsic calibration a few mm and about a degree off (not in the robot preset).
  e.camera_extrinsics_position = 0.005;
  e.camera_extrinsics_rotation = 1.0 * kDeg;
  return e;
}

// The flag of the camera model travels as the number 0 or 1.
constexpr const char* kCameraModelKey = "camera_model";

const std::vector<WorldErrorKey> kKeys = {
    {"encoder_position_step", ErrorCategory::encoders, "m, quantisation of a wrist coordinate",
     nullptr},
    {"encoder_yaw_step", ErrorCategory::encoders, "rad, quantisation of the wrist yaw", nullptr},
    {"encoder_position_noise", ErrorCategory::encoders, "m, sigma of a wrist coordinate", nullptr},
    {"encoder_yaw_noise", ErrorCategory::encoders, "rad, sigma of the wrist yaw", nullptr},
    {"encoder_velocity_scale_error", ErrorCategory::encoders,
     "relative error of the reported hand velocity", nullptr},
    {"encoder_delay", ErrorCategory::encoders, "s, age of the joints a reading reports", nullptr},
    {"controller_lag", ErrorCategory::controller, "s, first-order lag of the wrist reference",
     &WorldErrors::controller_lag},
    {"controller_tracking_error", ErrorCategory::controller, "m, sigma of the wrist's wander",
     &WorldErrors::controller_tracking_error},
    {"controller_error_time", ErrorCategory::controller, "s, correlation time of the wander",
     &WorldErrors::controller_error_time},
    {"table_friction_min", ErrorCategory::object, "per-trial table friction, lower bound",
     &WorldErrors::table_friction_min},
    {"table_friction_max", ErrorCategory::object, "per-trial table friction, upper bound",
     &WorldErrors::table_friction_max},
    {"table_friction_variation", ErrorCategory::object, "relative RMS variation along the table",
     &WorldErrors::table_friction_variation},
    {"table_friction_length", ErrorCategory::object, "m, correlation length of the variation",
     &WorldErrors::table_friction_length},
    {"static_friction_ratio", ErrorCategory::object, "static over kinetic friction (stick-slip)",
     &WorldErrors::static_friction_ratio},
    {"stick_speed", ErrorCategory::object, "m/s, below it the object sticks",
     &WorldErrors::stick_speed},
    {"finger_friction_min", ErrorCategory::object, "per-trial fingertip friction, lower bound",
     &WorldErrors::finger_friction_min},
    {"finger_friction_max", ErrorCategory::object, "per-trial fingertip friction, upper bound",
     &WorldErrors::finger_friction_max},
    {"skin_taxel_pitch", ErrorCategory::skin, "m, contacts reported at taxel centres",
     &WorldErrors::skin_taxel_pitch},
    {"skin_noise", ErrorCategory::skin, "m, sigma of a reported contact", &WorldErrors::skin_noise},
    {"skin_miss", ErrorCategory::skin, "probability a touching fingertip reports nothing",
     &WorldErrors::skin_miss},
    {"skin_spurious", ErrorCategory::skin, "probability a free fingertip reports a contact",
     &WorldErrors::skin_spurious},
    {"skin_force_threshold", ErrorCategory::skin, "N, lighter contacts are not felt",
     &WorldErrors::skin_force_threshold},
    {kCameraModelKey, ErrorCategory::camera, "1: the RGB-D model replaces the isotropic noise",
     nullptr},
    {"camera_axial_noise_base", ErrorCategory::camera, "m, sigma_z at the reference depth",
     &WorldErrors::camera_axial_noise_base},
    {"camera_axial_noise_quadratic", ErrorCategory::camera, "1/m, growth of sigma_z with z^2",
     &WorldErrors::camera_axial_noise_quadratic},
    {"camera_axial_noise_reference", ErrorCategory::camera, "m, depth of the least noise",
     &WorldErrors::camera_axial_noise_reference},
    {"camera_lateral_noise_px", ErrorCategory::camera, "px, lateral sigma",
     &WorldErrors::camera_lateral_noise_px},
    {"camera_depth_step", ErrorCategory::camera, "1/m, depth quantised in steps of it times z^2",
     &WorldErrors::camera_depth_step},
    {"camera_flying_pixels", ErrorCategory::camera, "probability an edge pixel gets a mixed depth",
     &WorldErrors::camera_flying_pixels},
    {"camera_edge_jump", ErrorCategory::camera, "m, a depth jump that makes an edge",
     &WorldErrors::camera_edge_jump},
    {"camera_holes", ErrorCategory::camera, "fraction of object pixels without depth",
     &WorldErrors::camera_holes},
    {"camera_latency", ErrorCategory::camera, "s, a cloud's age when it is delivered",
     &WorldErrors::camera_latency},
    {"camera_extrinsics_position", ErrorCategory::extrinsics, "m, error of the camera position",
     &WorldErrors::camera_extrinsics_position},
    {"camera_extrinsics_rotation_deg", ErrorCategory::extrinsics,
     "deg, error of the camera orientation", nullptr},
};

/// The EncoderErrors member a key names (a member pointer of WorldErrors cannot reach into it),
/// const or not as `e` is.
template <class Errors>
auto* encoder_field(Errors& e, const std::string& key) {
  using Field = decltype(&e.encoders.delay);
  if (key == "encoder_position_step") return &e.encoders.position_step;
  if (key == "encoder_yaw_step") return &e.encoders.yaw_step;
  if (key == "encoder_position_noise") return &e.encoders.position_noise;
  if (key == "encoder_yaw_noise") return &e.encoders.yaw_noise;
  if (key == "encoder_velocity_scale_error") return &e.encoders.velocity_scale_error;
  if (key == "encoder_delay") return &e.encoders.delay;
  return static_cast<Field>(nullptr);
}

/// Copies the values of one category from `from` into `to`.
void copy_category(ErrorCategory c, const WorldErrors& from, WorldErrors& to) {
  for (const auto& k : kKeys) {
    if (k.category == c) set_world_error(to, k.name, get_world_error(from, k.name));
  }
}

}  // namespace

const char* to_string(ErrorCategory c) {
  switch (c) {
    case ErrorCategory::encoders:
      return "encoders";
    case ErrorCategory::controller:
      return "controller";
    case ErrorCategory::object:
      return "object";
    case ErrorCategory::skin:
      return "skin";
    case ErrorCategory::camera:
      return "camera";
    case ErrorCategory::extrinsics:
      return "extrinsics";
  }
  return "?";
}

ErrorCategory error_category_from_string(const std::string& name) {
  for (ErrorCategory c : kErrorCategories) {
    if (name == to_string(c)) return c;
  }
  throw std::invalid_argument("unknown error category '" + name +
                              "' (encoders, controller, object, skin, camera, extrinsics)");
}

WorldErrors WorldErrors::ideal() { return WorldErrors{}; }

WorldErrors WorldErrors::robot() {
  std::vector<ErrorCategory> all;
  for (ErrorCategory c : kErrorCategories) {
    if (c != ErrorCategory::extrinsics) all.push_back(c);
  }
  return only(all);
}

WorldErrors WorldErrors::only(const std::vector<ErrorCategory>& categories) {
  const WorldErrors on = robot_values();
  WorldErrors e = ideal();
  for (ErrorCategory c : categories) copy_category(c, on, e);
  return e;
}

bool WorldErrors::encoders_on() const {
  const EncoderErrors& x = encoders;
  return x.position_step > 0 || x.yaw_step > 0 || x.position_noise > 0 || x.yaw_noise > 0 ||
         x.velocity_scale_error != 0 || x.delay > 0;
}

void WorldErrors::validate() const {
  WorldErrors copy = *this;  // set_world_error checks each value's range
  for (const auto& k : world_error_keys())
    set_world_error(copy, k.name, get_world_error(*this, k.name));
  if (table_friction_max < table_friction_min || finger_friction_max < finger_friction_min)
    throw std::invalid_argument("world errors: a friction's max is below its min");
}

const std::vector<WorldErrorKey>& world_error_keys() { return kKeys; }

const std::vector<std::string>& world_error_names() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> n;
    for (const auto& k : kKeys) n.push_back(k.name);
    return n;
  }();
  return names;
}

double get_world_error(const WorldErrors& errors, const std::string& key) {
  if (const double* f = encoder_field(errors, key)) return *f;
  if (key == kCameraModelKey) return errors.camera_model ? 1.0 : 0.0;
  if (key == "camera_extrinsics_rotation_deg") return errors.camera_extrinsics_rotation / kDeg;
  for (const auto& k : kKeys) {
    if (key == k.name && k.field) return errors.*(k.field);
  }
  throw std::invalid_argument("unknown world error '" + key + "'");
}

void set_world_error(WorldErrors& errors, const std::string& key, double value) {
  const WorldErrorKey* found = nullptr;
  for (const auto& k : kKeys) {
    if (key == k.name) found = &k;
  }
  if (!found) throw std::invalid_argument("unknown world error '" + key + "'");
  auto fail = [&](const char* rule) {
    throw std::invalid_argument("world error " + key + " " + rule + ", got " +
                                std::to_string(value));
  };
  if (!std::isfinite(value)) fail("must be finite");
  const std::string k = key;
  const bool probability = k == "skin_miss" || k == "skin_spurious" ||
                           k == "camera_flying_pixels" || k == "camera_holes";
  if (probability && !(value >= 0 && value <= 1)) fail("must be in [0, 1]");
  if (k == kCameraModelKey) {
    if (value != 0 && value != 1) fail("must be 0 or 1");
    errors.camera_model = value == 1;
    return;
  }
  if (k == "encoder_velocity_scale_error") {
    if (!(value > -0.5 && value < 0.5)) fail("must be in (-0.5, 0.5)");
  } else if (k == "static_friction_ratio") {
    if (value < 1) fail("must be >= 1");
  } else if (k == "table_friction_length" || k == "controller_error_time" ||
             k == "camera_edge_jump") {
    if (!(value > 0)) fail("must be > 0");
  } else if (value < 0) {
    fail("must be >= 0");
  }
  if (k == "camera_extrinsics_rotation_deg") {
    errors.camera_extrinsics_rotation = value * kDeg;
    return;
  }
  if (double* f = encoder_field(errors, k)) {
    *f = value;
    return;
  }
  errors.*(found->field) = value;
}

void apply_world_errors(const WorldErrors& e, std::uint64_t seed, Scenario& scenario) {
  e.validate();
  // Per-trial draws from their own stream of the trial's seed.
  std::mt19937_64 rng(seed ^ 0xa4093822299f31d0ULL);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const double table_u = unit(rng), finger_u = unit(rng);
  scenario.seed = seed;
  TableConfig& t = scenario.table;
  t.friction = e.table_friction_min + table_u * (e.table_friction_max - e.table_friction_min);
  t.friction_variation = e.table_friction_variation;
  t.friction_length = e.table_friction_length;
  t.static_friction_ratio = e.static_friction_ratio;
  t.stick_speed = e.stick_speed;
  const double finger =
      e.finger_friction_min + finger_u * (e.finger_friction_max - e.finger_friction_min);
  scenario.object.friction = finger;
  scenario.hand.fingertip_friction = finger;
  scenario.hand.reference_lag = e.controller_lag;
  scenario.hand.tracking_error = e.controller_tracking_error;
  scenario.hand.tracking_error_time = e.controller_error_time;
}

void apply_skin_errors(const WorldErrors& e, ContactSensorConfig& c) {
  c.taxel_pitch = e.skin_taxel_pitch;
  c.noise = e.skin_noise;
  c.miss_probability = e.skin_miss;
  c.spurious_probability = e.skin_spurious;
  c.force_threshold = e.skin_force_threshold;
}

void apply_camera_errors(const WorldErrors& e, DepthCameraConfig& c) {
  if (e.camera_model) {
    c.noise_sigma = 0.0;
    c.axial_noise_base = e.camera_axial_noise_base;
    c.axial_noise_quadratic = e.camera_axial_noise_quadratic;
    c.axial_noise_reference = e.camera_axial_noise_reference;
    c.lateral_noise_px = e.camera_lateral_noise_px;
    c.depth_step = e.camera_depth_step;
    c.flying_pixels = e.camera_flying_pixels;
    c.edge_jump = e.camera_edge_jump;
    c.holes = e.camera_holes;
  }
  // The believed camera: moved along its optical axis and turned about its vertical, the
  // largest effect for a given size of error.
  Pose error = Pose::identity();
  error.position = Vector3(0, 0, e.camera_extrinsics_position);
  error.orientation = Eigen::AngleAxisd(e.camera_extrinsics_rotation, Vector3::UnitY());
  c.extrinsics_error = error;
}

}  // namespace vtloc::sim
