#pragma once
// Command line of vtloc-experiment, validated into a plain struct.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "vtloc/control/hand_controller.h"
#include "vtloc/mupf/mismatch_correction.h"
#include "vtloc/mupf/tracking_setup.h"
#include "vtloc/sim/world_errors.h"

namespace vtloc::experiment {

enum class ScenarioKind { translation, rotation };
enum class FilterKind { standard, prediction_only, vision_only, corrected };

const char* to_string(ScenarioKind s);
const char* to_string(FilterKind f);

struct Options {
  ScenarioKind scenario = ScenarioKind::translation;
  std::vector<FilterKind> filters = {FilterKind::standard};  // the first one drives the hand
  std::string object = "box";
  double object_size = 0.0;   // > 0: rescale the object so its largest side has this length (m)
  double mismatch_deg = 0.0;  // encoder offset of the wrist yaw joint
  /// The corrected filter's error model (mupf::MismatchFrame): moving with the hand (default; an
  /// encoder offset is one) or fixed in the root frame.
  mupf::MismatchFrame mismatch_frame = mupf::MismatchFrame::hand;
  int trials = 1;
  std::uint64_t seed = 1;
  std::string out = "experiment-out";
  bool json = false;
  bool plots = true;
  bool exports = true;
  int particles = mupf::TrackingSetup{}.particles;
  int clouds = 4;             // clouds (0.5 s apart) for visual localisation
  bool depth_camera = false;  // ray-cast depth camera instead of the thesis cloud
  /// The ground-truth tracker of the real set-up beside the simulator's truth: during tracking,
  /// the colour camera's image of the board on the object every 0.1 s (vtloc-simulator's [rgb]
  /// camera) through groundtruth::BoardTracker, and each filter's error to its poses.
  bool tracker = false;
  /// The world's errors (sim::WorldErrors): --world robot (default) or ideal, --errors LIST,
  /// --world-set KEY=VALUE; `world_name` says which for the summary.
  sim::WorldErrors world = sim::WorldErrors::robot();
  std::string world_name = "robot";
  /// The filters' input: the hand's motion as its encoders measured it (default when the
  /// encoder errors are on) or the commanded fingertip velocity (the ideal world's default).
  bool measured_input = true;
  int localize_steps = 30;  // filter steps of the static localiser over the clouds
  double perturbation = 1;  // scale of the per-trial random initial-pose perturbation
  bool quiet = false;
  /// Run each trial through the daemons (through_modules.h); the simulator's real-time factor.
  bool through_modules = false;
  double real_time_factor = 1.0;
  /// Start tracking from particles around the true pose instead of the visual estimate (isolates
  /// tracking from localisation).
  bool start_from_truth = false;
  /// Feed the commanded rotation of the hand (about the vertical through the estimated centre)
  /// as input during a rotation (default); false: only the linear fingertip velocity, as the
  /// thesis did, so the filter predicts a translation along the fingertip's circle.
  bool angular_input = true;
  /// Report the weighted mean of the tracking particles (default) or the Saha MAP particle.
  bool mean_estimate = mupf::TrackingSetup{}.mean_estimate;
  /// Simulate the object's collisions with its convex slabs (exact for the bottle) instead of
  /// its convex hull (sim::ObjectConfig::layered_collision).
  bool layered_collision = false;
  /// Drag along the far face's inward normal (default), or along root +x as the thesis did.
  bool drag_along_normal = control::ControllerConfig{}.drag_along_face_normal;
  /// Tracking process noise per second: x and y (m^2/s), z, roll and pitch (tiny when planar:
  /// the object slides on the table), yaw (rad^2/s). planar = false (the thesis) uses q_xy for
  /// every position axis and q_yaw for every rotation axis.
  bool planar = true;
  double q_xy = mupf::TrackingSetup{}.process_noise[0];
  double q_yaw = mupf::TrackingSetup{}.process_noise[5];
  /// Push: ratio of the horizontal translational process noise across the pushing direction to
  /// q_xy along it (1 = isotropic). The fingertips hold the box sideways, so little motion is
  /// expected across the push, and the contacts on the pushed face cannot observe it: with 1 the
  /// filter's mean drifts there (push RMSE 3.15 mm over seeds 1-10, 2.80 over seeds 11-30), with
  /// 0.01 it does not (1.94 and 2.33 mm). Applied to steps whose hand motion is a pure translation
  /// (mupf::push_aligned_noise), so not to the rotation, where the box is dragged sideways (16.8
  /// mm against 7.4 when applied), unless --linear-input feeds it as a translation.
  double q_across = mupf::TrackingSetup{}.push_cross_noise_ratio;
  /// Tactile outlier probability of the robust likelihood (FilterConfig::tactile); unset: the
  /// library's default.
  std::optional<double> tactile_outliers;
  /// Tracking resamples when N_eff < resample_threshold · N (FilterConfig::resample_threshold).
  double resample_threshold = mupf::TrackingSetup{}.resample_threshold;
  /// The filters receive (1 + velocity_bias) times the commanded hand velocity (linear and
  /// angular) as input; the world moves with the commanded one. A miscalibrated input that only
  /// the contacts can correct: prediction-only drifts by the bias times the distance pushed.
  double velocity_bias = 0.0;
};

/// Throws std::invalid_argument with a one-line reason on bad input. Returns nullopt for --help
/// (after printing the usage to stdout).
std::optional<Options> parse_options(int argc, char** argv);
std::string usage();

}  // namespace vtloc::experiment
