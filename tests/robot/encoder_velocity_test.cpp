// The encoders' velocity (robot/encoder_velocity.h): the finite difference of consecutive wrist
// poses, so that velocity × interval, turned about the interval's start, reproduces each pose.
#include "vtloc/robot/encoder_velocity.h"

#include <gtest/gtest.h>

#include <cmath>

#include "vtloc/geometry/pose.h"

using namespace vtloc;

TEST(EncoderVelocity, IntervalsSumToTheEncodersDisplacement) {
  robot::EncoderVelocity ev;
  control::RobotState s;
  // A wrist on a curved path that turns about the vertical, sampled unevenly.
  auto wrist_at = [](double t) {
    geometry::Pose p;
    p.position = {0.1 * std::sin(t), -0.05 * t * t, 0.02 * t};
    p.orientation = Eigen::AngleAxisd(0.7 * t, geometry::Vector3::UnitZ());
    return p;
  };
  s.time = 0.0;
  s.wrist = wrist_at(0.0);
  s.linear_velocity = {9, 9, 9};  // whatever the source said is replaced
  ev.apply(s);
  EXPECT_EQ(s.linear_velocity, geometry::Vector3::Zero());  // nothing to difference yet
  EXPECT_EQ(s.angular_velocity, geometry::Vector3::Zero());
  geometry::Pose integrated = wrist_at(0.0);
  double t = 0.0;
  for (int k = 1; k <= 50; ++k) {
    const double dt = 0.01 + 0.004 * (k % 3);
    t += dt;
    s.time = t;
    s.wrist = wrist_at(t);
    ev.apply(s);
    // Rotate by ω·dt about the interval's start, then translate by v·dt.
    const geometry::Vector3 pivot = ev.interval_start();
    const Eigen::Quaterniond turn = geometry::exp_so3(s.angular_velocity * dt);
    integrated.position = turn * (integrated.position - pivot) + pivot + s.linear_velocity * dt;
    integrated.orientation = turn * integrated.orientation;
  }
  EXPECT_NEAR((integrated.position - wrist_at(t).position).norm(), 0.0, 1e-12);
  EXPECT_NEAR(integrated.orientation.angularDistance(wrist_at(t).orientation), 0.0, 1e-12);
  EXPECT_NEAR(s.angular_velocity.z(), 0.7, 1e-9);  // the yaw rate, exactly (constant)
  // A repeated time stamp gives no velocity rather than a division by zero.
  ev.apply(s);
  EXPECT_EQ(s.linear_velocity, geometry::Vector3::Zero());
}
