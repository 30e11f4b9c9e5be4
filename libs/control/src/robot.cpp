#include "vtloc/control/robot.h"

#include <cmath>
#include <numbers>

namespace vtloc::control {

Pose wrist_pose(const Vector3& position, double yaw) {
  Pose p;
  p.position = position;
  p.orientation = Eigen::Quaterniond(Eigen::AngleAxisd(yaw, Vector3::UnitZ()));
  return p;
}

double wrist_yaw(const Pose& wrist, double near) {
  const Vector3 x = wrist.orientation * Vector3::UnitX();
  double yaw = std::atan2(x.y(), x.x());
  constexpr double kTurn = 2.0 * std::numbers::pi;
  yaw += kTurn * std::round((near - yaw) / kTurn);
  return yaw;
}

HandJoints joints_of(const RobotState& state, double yaw_near) {
  HandJoints j;
  j.wrist = state.wrist.position;
  j.yaw = wrist_yaw(state.wrist, yaw_near);
  j.flexion = state.fingers;
  return j;
}

}  // namespace vtloc::control
