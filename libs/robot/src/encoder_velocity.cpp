#include "vtloc/robot/encoder_velocity.h"

#include "vtloc/geometry/pose.h"

namespace vtloc::robot {

void EncoderVelocity::apply(control::RobotState& s) {
  s.linear_velocity.setZero();
  s.angular_velocity.setZero();
  start_ = s.wrist.position;
  if (previous_) {
    const double dt = s.time - previous_->time;
    if (dt > 0.0) {
      start_ = previous_->wrist.position;
      s.linear_velocity = (s.wrist.position - previous_->wrist.position) / dt;
      s.angular_velocity =
          geometry::log_so3(s.wrist.orientation * previous_->wrist.orientation.conjugate()) / dt;
    }
  }
  previous_ = s;
}

}  // namespace vtloc::robot
