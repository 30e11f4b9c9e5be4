#pragma once
// --tracker: the real set-up's ground truth in the simulated trial. The simulator's colour
// camera (vtloc-simulator's [rgb] defaults: 640 x 480, 60°, the thesis eye) images the marker
// board printed on the object's top face, and groundtruth::BoardTracker (vtloc-gtruth-tracker's
// assembly) turns each image into the object's pose, every 0.1 s of simulated time.
#include <optional>

#include "vtloc/geometry/triangle_mesh.h"
#include "vtloc/groundtruth/board_tracker.h"
#include "vtloc/sim/colour_camera.h"

namespace vtloc::experiment {

class TrackerRig {
 public:
  /// Throws std::invalid_argument when the board does not fit on the object's top face.
  TrackerRig(const geometry::TriangleMesh& object, std::uint64_t seed);
  /// Whether an image is due at simulated time `time` (then the next one is 0.1 s later).
  bool due(double time);
  /// The tracker's object pose in the image of the world now (nullopt: board not seen).
  std::optional<geometry::Pose> track(const sim::World& world);

 private:
  static constexpr double kPeriod = 0.1;  // s, vtloc-simulator's [rgb] period
  sim::ColourCamera camera_;
  groundtruth::BoardTracker tracker_;
  double next_ = -1.0;
};

}  // namespace vtloc::experiment
