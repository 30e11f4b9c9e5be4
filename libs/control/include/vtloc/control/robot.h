#pragma once
// The robot as the control phases see it: what they read each control period (RobotState) and
// what they send back (RobotCommand). A simulator or a bridge to a real robot (an iCub Cartesian
// controller for the wrist and the hand's control boards for the fingers) implements it; the
// phases know nothing else of the robot. All quantities are SI, in the robot root frame.
#include <array>

#include "vtloc/geometry/hand_model.h"
#include "vtloc/geometry/pose.h"

namespace vtloc::control {

using geometry::Finger;
using geometry::HandGeometry;
using geometry::HandJoints;
using geometry::kAllFingers;
using geometry::kFingerCount;
using geometry::Pose;
using geometry::Vector3;

/// Proximal and distal flexion (rad) per finger, indexed by Finger.
using FingerJoints = std::array<std::array<double, 2>, kFingerCount>;

struct RobotState {
  double time = 0.0;  // s, the robot's clock (simulated time in simulation)
  /// Wrist frame -> root frame from the encoders' forward kinematics (not the commanded pose).
  Pose wrist;
  /// Wrist velocity from the encoders: of the wrist origin (m/s) and angular (rad/s).
  Vector3 linear_velocity = Vector3::Zero();
  Vector3 angular_velocity = Vector3::Zero();
  FingerJoints fingers{};
  /// Which fingertips touch something (a fingertip skin's contact flags).
  std::array<bool, kFingerCount> touching{};
};

struct RobotCommand {
  /// Wrist pose target and its feed-forward velocity (zero when holding a pose).
  Pose wrist;
  Vector3 linear_velocity = Vector3::Zero();
  Vector3 angular_velocity = Vector3::Zero();
  FingerJoints fingers{};  // joint position targets
};

/// The wrist pose of a hand whose wrist turns only about the vertical (the simulated hand).
Pose wrist_pose(const Vector3& position, double yaw);
/// Yaw of a wrist pose (its x axis projected on the horizontal plane), taken on the branch
/// nearest to `near` so that a yaw servo never sees a 2 pi jump.
double wrist_yaw(const Pose& wrist, double near = 0.0);
/// The joints of the reduced hand (wrist position, yaw, fingers) that a state describes.
HandJoints joints_of(const RobotState& state, double yaw_near = 0.0);

}  // namespace vtloc::control
