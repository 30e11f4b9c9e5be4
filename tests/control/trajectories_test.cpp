// Thesis trajectories against their closed forms and numerical integration.
#include "vtloc/control/trajectories.h"

#include <gtest/gtest.h>

#include <numbers>

namespace vtloc::control {
namespace {

template <class Path>
Vector3 integrate_velocity(const Path& path, double t_end, int steps) {
  Vector3 p = path.position(0.0);
  const double dt = t_end / steps;
  for (int i = 0; i < steps; ++i) p += path.velocity((i + 0.5) * dt) * dt;  // midpoint rule
  return p;
}

TEST(Trajectories, MinimumJerkPushOfTheThesis) {
  const MinimumJerk push{Vector3(0.1, 0.2, 0.3), Vector3(0.17, 0, 0), 4.0};
  EXPECT_LT((push.position(0.0) - push.start).norm(), 1e-15);
  EXPECT_LT((push.position(4.0) - (push.start + push.delta)).norm(), 1e-15);
  EXPECT_LT((push.position(9.0) - (push.start + push.delta)).norm(), 1e-15);
  // Peak speed 1.875 delta / T at mid-time; zero at both ends.
  EXPECT_NEAR(push.velocity(2.0).x(), 1.875 * 0.17 / 4.0, 1e-12);
  EXPECT_NEAR(push.velocity(1e-6).norm(), 0.0, 1e-9);
  EXPECT_LT((integrate_velocity(push, 4.0, 4000) - push.position(4.0)).norm(), 1e-8);
  EXPECT_LT(
      (push.position(1.0) - push.start - push.delta * (10.0 / 64 - 15.0 / 256 + 6.0 / 1024)).norm(),
      1e-15);
}

TEST(Trajectories, ConstantVelocityPull) {
  const ConstantVelocity pull{Vector3::Zero(), Vector3(0.10, 0, 0), 2.0};
  EXPECT_NEAR(pull.velocity(0.5).x(), 0.05, 1e-15);
  EXPECT_EQ(pull.velocity(2.0).norm(), 0.0);
  EXPECT_NEAR(pull.position(1.0).x(), 0.05, 1e-15);
}

TEST(Trajectories, RotationAboutTheVerticalThroughTheCentre) {
  const double rate = -15.0 * std::numbers::pi / 180.0;
  const VerticalRotation r{Vector3(-0.4, 0, -0.07), Vector3(-0.5, 0.05, -0.05), rate, 4.0};
  const Vector3 radius0 = r.start - r.centre;
  for (double t : {0.0, 1.3, 3.9}) {
    const Vector3 radius = r.position(t) - r.centre;
    EXPECT_NEAR(radius.norm(), radius0.norm(), 1e-12);
    EXPECT_NEAR(radius.z(), radius0.z(), 1e-12);
    const Vector3 v = r.velocity(t);
    EXPECT_NEAR(v.dot(radius), 0.0, 1e-12);
    EXPECT_NEAR(v.norm(), std::abs(rate) * Vector3(radius.x(), radius.y(), 0).norm(), 1e-12);
  }
  EXPECT_NEAR(r.angle(10.0), -60.0 * std::numbers::pi / 180.0, 1e-12);
  EXPECT_LT((integrate_velocity(r, 4.0, 20000) - r.position(4.0)).norm(), 1e-8);
}

}  // namespace
}  // namespace vtloc::control
