#include "hand_message.h"

#include <stdexcept>
#include <string>

#include "vtloc/control/robot.h"
#include "vtloc/robot/robot_messages.h"

namespace vtloc::viewer {

HandDrawing hand_from_bottle(const ports::Bottle& b, double max_coordinate) {
  const control::RobotState state = robot::read_state(b, 0.0);
  if (!(state.wrist.position.norm() <= max_coordinate)) {
    throw std::invalid_argument("wrist farther than max_coordinate " +
                                std::to_string(max_coordinate) + " m from the origin");
  }
  const geometry::HandJoints joints = control::joints_of(state);
  const geometry::HandGeometry hand;
  HandDrawing d;
  d.wrist = state.wrist.position;
  for (geometry::Finger f : geometry::kAllFingers)
    d.fingertips[static_cast<std::size_t>(f)] = geometry::fingertip_position(hand, joints, f);
  return d;
}

}  // namespace vtloc::viewer
