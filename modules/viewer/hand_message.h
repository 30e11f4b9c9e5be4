#pragma once
// What the viewer draws of the hand, from the robot state on hand:i (libs/robot
// robot_messages.h, the simulator's right_hand/state:o): the wrist and the fingertip centres,
// by libs/geometry's forward kinematics of the hand.
#include <array>

#include "vtloc/geometry/hand_model.h"
#include "vtloc/ports/bottle.h"

namespace vtloc::viewer {

struct HandDrawing {
  geometry::Vector3 wrist = geometry::Vector3::Zero();
  std::array<geometry::Vector3, geometry::kFingerCount> fingertips{};  // indexed by Finger
};

/// The hand in a state message. Throws std::invalid_argument with a one-line reason for a
/// message robot::read_state refuses or a wrist farther than `max_coordinate` from the origin.
HandDrawing hand_from_bottle(const ports::Bottle& b, double max_coordinate);

}  // namespace vtloc::viewer
