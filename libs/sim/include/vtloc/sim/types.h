#pragma once
// Plain data produced by the simulated sensors, in the robot root frame (iCub: x backwards,
// y right, z up), i.e. the same data a real robot's drivers would deliver to the filter.
#include <array>
#include <cstdint>
#include <string_view>
#include <vector>

#include "vtloc/geometry/pose.h"

namespace vtloc::sim {

using geometry::Pose;
using geometry::Vector3;

/// Fingers of the simulated right hand. The numbering follows the thesis logs (0 thumb, 1 index,
/// 2 middle, 3 ring).
enum class Finger : std::uint8_t { thumb = 0, index = 1, middle = 2, ring = 3 };
inline constexpr std::size_t kFingerCount = 4;
inline constexpr std::array<Finger, kFingerCount> kAllFingers = {Finger::thumb, Finger::index,
                                                                 Finger::middle, Finger::ring};
std::string_view finger_name(Finger finger);

/// A point cloud with the simulated time of its acquisition.
struct PointCloud {
  double time = 0.0;
  std::vector<Vector3> points;  // root frame
};

/// One fingertip touching the object.
struct FingertipContact {
  Finger finger = Finger::middle;
  /// What the robot measures: fingertip forward kinematics from (possibly offset) encoders,
  /// moved from the sphere centre by the tip radius along the sensed contact direction.
  Vector3 point = Vector3::Zero();
  /// Fingertip sphere centre from the same (possibly offset) kinematics.
  Vector3 tip_centre = Vector3::Zero();
  /// Ground truth from the physics engine: contact position and normal (pointing from the object
  /// into the fingertip), root frame.
  Vector3 true_point = Vector3::Zero();
  Vector3 true_normal = Vector3::Zero();
};

struct Contacts {
  double time = 0.0;
  std::vector<FingertipContact> fingertips;  // at most one per finger, ordered by finger id

  bool touching(Finger finger) const;
};

struct TimedPose {
  double time = 0.0;
  Pose pose;  // object frame -> root frame
};

}  // namespace vtloc::sim
