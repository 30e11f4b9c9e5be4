#pragma once
// The wrist's velocity as a robot interface computes it from its encoders: the finite difference
// of consecutive forward-kinematics poses over their time stamps. Velocity × interval then sums
// exactly to the displacement the encoders saw, which a physics engine's instantaneous joint
// velocity sampled at the end of each step does not (it under-reports the thesis push by 5 %:
// 162 instead of 170 mm), and the localizer integrates these messages into the hand's motion.
#include <optional>

#include "vtloc/control/robot.h"

namespace vtloc::robot {

class EncoderVelocity {
 public:
  /// Sets `s.linear_velocity` (of the wrist origin) and `s.angular_velocity` (root frame) from
  /// the previous state given here; the first state, or one whose time did not advance, gets
  /// zero velocity.
  void apply(control::RobotState& s);
  /// The wrist's position at the start of the interval the last velocity covers: the pivot about
  /// which that interval's rotation, followed by its translation, moves the wrist exactly.
  const control::Vector3& interval_start() const { return start_; }
  void reset() { previous_.reset(); }

 private:
  std::optional<control::RobotState> previous_;
  control::Vector3 start_ = control::Vector3::Zero();
};

}  // namespace vtloc::robot
