#pragma once
// The viewer's automatic camera: where to put it so that a set of points is wholly in view, and
// how it follows that place as the scene moves.
//
// Framing keeps the configured viewing direction (target - eye) and up vector and moves the
// camera along that direction: the target becomes the centre of the points' bounding box and
// the distance is the one at which the sphere around that box (radius times margin, at least
// min_radius) fits inside both the vertical and the horizontal view angle. A sphere that fits
// is inside the image whatever the view, so anything inside it is too.
#include <optional>
#include <vector>

#include "scene.h"
#include "viewer_settings.h"
#include "vtloc/geometry/pose.h"

namespace vtloc::viewer {

struct CameraPose {
  geometry::Vector3 eye = geometry::Vector3::Zero();
  geometry::Vector3 target = geometry::Vector3::Zero();
};

/// The configured camera (eye and target as given).
CameraPose fixed_camera(const CameraSettings& camera);

/// The camera that frames `points` (nullopt when there are none).
std::optional<CameraPose> frame_points(const std::vector<geometry::Vector3>& points,
                                       const CameraSettings& camera);

/// What auto framing keeps in view: the corners of the model's bounding box (`model_box`, 8
/// points in the object frame) at the estimate, the truth and the tracker's pose, the cloud's
/// bounding box, the contacts, the wrist and the fingertips, and the root frame's origin and
/// axis ends when `axes_length` > 0.
std::vector<geometry::Vector3> framing_points(const Scene& scene,
                                              const std::vector<geometry::Vector3>& model_box,
                                              double axes_length);

/// The 8 corners of the axis-aligned bounding box of `vertices`.
std::vector<geometry::Vector3> bounding_box_corners(const std::vector<geometry::Vector3>& vertices);

/// Follows a moving goal: the first goal is taken as it is, then each update moves eye and
/// target towards the goal by 1 - exp(-dt / follow_time) of the way (follow_time 0: jumps).
class CameraFollower {
 public:
  explicit CameraFollower(double follow_time) : follow_time_(follow_time) {}
  /// The camera after `dt` seconds spent moving towards `goal`.
  CameraPose update(const CameraPose& goal, double dt);

 private:
  double follow_time_;
  std::optional<CameraPose> current_;
};

}  // namespace vtloc::viewer
