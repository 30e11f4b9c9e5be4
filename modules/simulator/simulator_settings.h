#pragma once
// What conf/simulator.ini (and the command line) may say, validated once into a plain struct.
#include <cstdint>
#include <string>

#include "vtloc/groundtruth/board.h"
#include "vtloc/ports/resource_finder.h"
#include "vtloc/sim/colour_camera.h"
#include "vtloc/sim/depth_camera.h"
#include "vtloc/sim/thesis_cloud.h"
#include "vtloc/sim/world_errors.h"

namespace vtloc::simulator {

enum class CloudMode { thesis, camera, off };

/// [rgb]: the RGB-D camera's images (camera/rgb:o, camera/depth:o) and the marker board on the
/// object that vtloc-gtruth-tracker follows.
struct ImageSettings {
  bool enabled = false;
  sim::ColourCameraConfig camera;
  double period = 0.1;  // simulated s between images
  bool board = true;    // the board glued on the object
  groundtruth::BoardSpec board_spec;
  /// The object frame in the board frame (groundtruth::sheet_to_object for a box: the printed
  /// sheet in the corner of the top face; `board_offset` gives its translation).
  geometry::Pose object_in_board;
};

struct SimulatorSettings {
  std::string name = "vtloc-simulator";  // port prefix
  std::string object = "thesis_box";     // preset or mesh file
  double mass = 0.8;                     // kg
  std::uint64_t seed = 1;                // every sensor's generator derives from it
  /// > 0: the object's start pose is perturbed from `seed` as in vtloc-experiment's trials
  /// (sim::perturb_thesis_pose; 1 = ±2 cm, ±10°); 0 = the thesis pose.
  double perturbation = 0.0;
  double period = 0.01;  // module cycle, wall-clock s
  /// Simulated seconds per wall-clock second; 0 runs as fast as possible (fast_step simulated
  /// seconds per cycle).
  double real_time_factor = 1.0;
  double fast_step = 0.1;
  double control_period = 0.01;       // simulated s between robot states and contacts
  double ground_truth_period = 0.01;  // simulated s between ground-truth messages
  /// [robot]: added to the true joints to give the encoders (the visuo-tactile mismatch), and
  /// simulated s after the last command at which its feed-forward velocity drops to zero.
  sim::HandJoints encoder_offset;
  double command_timeout = 0.2;
  CloudMode cloud_mode = CloudMode::thesis;
  sim::ThesisCloudConfig thesis;  // [cloud]
  sim::DepthCameraConfig camera;  // [camera]
  double camera_period = 0.5;
  /// [world]: the world's errors (sim::WorldErrors): `preset ideal|robot`, `errors LIST`, and
  /// each value by its key.
  sim::WorldErrors errors = sim::WorldErrors::ideal();
  ImageSettings images;  // [rgb]
};

/// Throws ports::ConfigError (file, line, key, "did you mean") on unknown keys or bad values.
SimulatorSettings read_settings(const ports::ResourceFinder& rf);

}  // namespace vtloc::simulator
