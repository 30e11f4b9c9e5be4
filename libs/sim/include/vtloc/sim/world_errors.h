#pragma once
// The errors a real robot has and the ideal simulated world does not, each a named value with a
// default from a cited source (conf/README.md, "The simulated world's errors", gives the
// sources), grouped in the categories a user turns on or off:
//
//   encoders    the hand's motion as the robot measures it: encoder quantisation, noise, a
//               kinematic scale error, the delay of the control loop
//   controller  a Cartesian controller's lag and tracking error (the wrist does not go exactly
//               where it is commanded)
//   object      the object does not move exactly with the hand: table friction that varies
//               between trials and along the table, stick–slip, fingertips that slide
//   skin        contacts as a fingertip skin reports them: taxel centres, noise, missed and
//               spurious contacts, a pressure threshold
//   camera      an RGB-D camera: depth noise growing with z², depth quantisation, flying pixels
//               at edges, holes, latency
//   extrinsics  (not in the robot preset) an error in the camera's extrinsics
//
// The errors live in the world (libs/sim) and in the simulated robot's encoders (libs/robot),
// never in the filter, which is not told them.
#include <cstdint>
#include <string>
#include <vector>

#include "vtloc/sim/contact_sensor.h"
#include "vtloc/sim/depth_camera.h"
#include "vtloc/sim/scenario.h"

namespace vtloc::sim {

enum class ErrorCategory { encoders, controller, object, skin, camera, extrinsics };
inline constexpr ErrorCategory kErrorCategories[] = {
    ErrorCategory::encoders, ErrorCategory::controller, ErrorCategory::object,
    ErrorCategory::skin,     ErrorCategory::camera,     ErrorCategory::extrinsics};
const char* to_string(ErrorCategory c);
/// Throws std::invalid_argument naming the valid categories.
ErrorCategory error_category_from_string(const std::string& name);

/// The hand's joints as its encoders report them (applied by robot::SimulatedEncoders).
struct EncoderErrors {
  double position_step = 0.0;   // m: quantisation of each wrist coordinate
  double yaw_step = 0.0;        // rad: quantisation of the wrist yaw
  double position_noise = 0.0;  // m: σ of each wrist coordinate's reading
  double yaw_noise = 0.0;       // rad
  /// Relative error of the hand velocity the robot reports (velocity:o, the filter's input), its
  /// positions unbiased: velocities from the motor encoders through a transmission (cables,
  /// pulleys) whose real ratio is a few % off the nominal one, positions from the joint encoders.
  double velocity_scale_error = 0.0;
  double delay = 0.0;  // s: a reading at t reports the joints at t − delay
};

/// Every error of the world as one flat set of named values (world_error_keys()).
struct WorldErrors {
  EncoderErrors encoders;
  // controller
  double controller_lag = 0.0;             // s: first-order lag of the wrist reference
  double controller_tracking_error = 0.0;  // m: σ of a slowly varying wrist position error
  double controller_error_time = 0.5;      // s: correlation time of that error
  // object
  double table_friction_min = 0.1;  // per trial, uniform in [min, max] (the thesis: 0.1)
  double table_friction_max = 0.1;
  double table_friction_variation = 0.0;  // relative RMS variation along the table
  double table_friction_length = 0.05;    // m: its correlation length
  double static_friction_ratio = 1.0;     // static / kinetic (> 1: stick–slip)
  double stick_speed = 0.002;             // m/s: below it the object sticks
  double finger_friction_min = 1.0;       // fingertip on object, per trial uniform
  double finger_friction_max = 1.0;
  // skin
  double skin_taxel_pitch = 0.0;      // m: reported at the nearest taxel centre (0: exact point)
  double skin_noise = 0.0;            // m: σ per coordinate of a reported contact
  double skin_miss = 0.0;             // probability that a touching fingertip reports nothing
  double skin_spurious = 0.0;         // probability that a free fingertip reports a contact
  double skin_force_threshold = 0.0;  // N: lighter contacts are not reported
  // camera (RGB-D, the noise model of Nguyen et al. 2012 and the quantisation of Khoshelham and
  // Elberink 2012; when on, it replaces the depth camera's isotropic noise)
  bool camera_model = false;
  double camera_axial_noise_base = 0.0;       // m: σ_z = base + quadratic · (z − ref)²
  double camera_axial_noise_quadratic = 0.0;  // 1/m
  double camera_axial_noise_reference = 0.4;  // m
  double camera_lateral_noise_px = 0.0;       // σ_L = px · z / f
  double camera_depth_step = 0.0;             // 1/m: depth quantised in steps of coefficient · z²
  double camera_flying_pixels = 0.0;  // probability that a depth-edge pixel gets a mixed depth
  double camera_edge_jump = 0.02;     // m: a neighbour this much farther or nearer is an edge
  double camera_holes = 0.0;          // fraction of pixels with no depth
  double camera_latency = 0.0;        // s: a cloud shows the scene this long before its delivery
  // extrinsics
  double camera_extrinsics_position = 0.0;  // m: the camera's believed position is off by this
  double camera_extrinsics_rotation = 0.0;  // rad: and its believed orientation turned by this

  /// The ideal world (today's): every error off.
  static WorldErrors ideal();
  /// Every category but extrinsics at its cited default.
  static WorldErrors robot();
  /// The ideal world with only the given categories at their defaults (extrinsics: 5 mm, 1°).
  static WorldErrors only(const std::vector<ErrorCategory>& categories);

  bool encoders_on() const;
  /// Whether a camera error is on (the RGB-D model or an extrinsics error): the clouds must
  /// then come from the camera for the error to exist.
  bool camera_on() const {
    return camera_model || camera_extrinsics_position != 0 || camera_extrinsics_rotation != 0;
  }
  /// Throws std::invalid_argument naming the key on a value out of range.
  void validate() const;
};

/// One named value of WorldErrors, for configuration files and command lines.
struct WorldErrorKey {
  const char* name;
  ErrorCategory category;
  const char* description;
  double WorldErrors::*field;  // nullptr for the camera_model flag (encoded as 0/1)
};
const std::vector<WorldErrorKey>& world_error_keys();
/// The keys' names, in the same order.
const std::vector<std::string>& world_error_names();
/// Sets the named value; throws std::invalid_argument on an unknown key or a value out of
/// range.
void set_world_error(WorldErrors& errors, const std::string& key, double value);
double get_world_error(const WorldErrors& errors, const std::string& key);

/// The world side: per-trial friction drawn from `seed`, the controller's and the table's
/// models, written into the scenario.
void apply_world_errors(const WorldErrors& errors, std::uint64_t seed, Scenario& scenario);
/// The skin side: taxels, noise, missed and spurious contacts, threshold.
void apply_skin_errors(const WorldErrors& errors, ContactSensorConfig& config);
/// The camera side: the RGB-D noise model, holes, flying pixels, extrinsics.
void apply_camera_errors(const WorldErrors& errors, DepthCameraConfig& config);

}  // namespace vtloc::sim
