#pragma once
// Plain data produced by the simulated sensors, in the robot root frame (iCub: x backwards,
// y right, z up), i.e. the same data a real robot's drivers would deliver to the filter.
#include <array>
#include <cstdint>
#include <string_view>
#include <vector>

#include "vtloc/geometry/hand_model.h"
#include "vtloc/geometry/pose.h"

namespace vtloc::sim {

using geometry::Pose;
using geometry::Vector3;

// The hand's description is shared with libs/control (vtloc/geometry/hand_model.h).
using geometry::Finger;
using geometry::finger_direction;
using geometry::finger_name;
using geometry::FingerGeometry;
using geometry::fingertip_offset;
using geometry::fingertip_position;
using geometry::HandGeometry;
using geometry::HandJoints;
using geometry::kAllFingers;
using geometry::kFingerCount;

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
  /// into the fingertip), root frame; NaN and zero for a spurious reading of the skin.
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
