// The control phases without a world: plans against the geometry they are made of, refusals,
// and the command a state sequence produces.
#include "vtloc/control/hand_controller.h"

#include <gtest/gtest.h>

#include <numbers>

#include "vtloc/geometry/object_library.h"

namespace vtloc::control {
namespace {

using geometry::finger_direction;

RobotState home_state(double time = 0.0) {
  RobotState s;
  s.time = time;
  s.wrist = wrist_pose({-0.25, 0.27, 0.11}, 0.0);
  for (auto& f : s.fingers) f = {0.17, 0.17};
  return s;
}

TEST(Controller, PushIsRefusedWithoutAnApproach) {
  HandController c(HandGeometry{}, {}, geometry::make_preset("thesis_box"));
  c.push();
  const auto out = c.update(home_state());
  EXPECT_EQ(out.phase, Phase::idle);
  EXPECT_FALSE(out.tactile);
  EXPECT_FALSE(c.message().empty());
  // The hand holds where it is: the command is the state it read.
  EXPECT_LT((out.command.wrist.position - home_state().wrist.position).norm(), 1e-12);
  EXPECT_EQ(out.command.linear_velocity.norm(), 0.0);
}

TEST(Controller, ApproachPlanReachesBeyondTheFarFace) {
  ControllerConfig config;
  HandController c(HandGeometry{}, config, geometry::make_preset("thesis_box"));
  Pose estimate;
  estimate.position = {-0.40, 0.0, -0.0725};
  estimate.orientation = Eigen::AngleAxisd(2.17, Vector3::UnitZ());
  const ApproachPlan plan = c.plan_approach(estimate, false);
  // Box axes at yaw 2.17: the +y axis (-0.83, -0.56) is the most "away from the robot" (-x).
  const Vector3 y_axis = estimate.orientation * Vector3::UnitY();
  EXPECT_LT((plan.face_normal - y_axis).norm(), 1e-9);
  EXPECT_NEAR(plan.top, -0.045, 1e-9);
  // Fingers point along the face normal.
  EXPECT_LT((finger_direction(plan.yaw) - plan.face_normal).norm(), 1e-9);
  EXPECT_NEAR((plan.knuckle - estimate.position).dot(plan.face_normal),
              0.085 + config.knuckle_outset, 1e-9);
  // Corner: shifted a quarter of the 0.24 m edge, on the side the clockwise turn pulls.
  const ApproachPlan corner = c.plan_approach(estimate, true);
  const Vector3 shift = corner.knuckle - plan.knuckle;
  EXPECT_NEAR(shift.norm(), 0.06, 1e-9);
  const Vector3 pull = Vector3(0, 0, config.rotate_rate).cross(corner.knuckle - estimate.position);
  EXPECT_LT(pull.dot(plan.face_normal), 0.0);
}

// An approach's wrist path ends at the plan's wrist pose, with the fingers opened, whatever the
// robot does in between (here: it follows every command exactly).
TEST(Controller, ApproachDrivesTheWristToThePlannedPose) {
  HandController c(HandGeometry{}, {}, geometry::make_preset("thesis_box"));
  Pose estimate;
  estimate.position = {-0.40, 0.0, -0.0725};
  estimate.orientation = Eigen::AngleAxisd(2.17, Vector3::UnitZ());
  const ApproachPlan plan = c.plan_approach(estimate, false);
  c.approach(estimate);
  RobotState s = home_state();
  ControlOutput out;
  for (int k = 0; k < 3000 && (k == 0 || out.phase == Phase::approach_arm); ++k) {
    s.time = 0.01 * k;
    out = c.update(s);
    s.wrist = out.command.wrist;  // an ideal robot
    s.fingers = out.command.fingers;
  }
  ASSERT_EQ(out.phase, Phase::approach_fingers);
  EXPECT_LT((out.command.wrist.position - plan.wrist).norm(), 1e-9);
  EXPECT_NEAR(wrist_yaw(out.command.wrist, plan.yaw), plan.yaw, 1e-9);
  // No finger touches: they close until fully flexed, and the approach then fails (none touched).
  for (int k = 0; k < 3000 && !c.idle(); ++k) {
    s.time += 0.01;
    out = c.update(s);
    s.fingers = out.command.fingers;
  }
  EXPECT_TRUE(c.idle());
  EXPECT_FALSE(c.approach_done());
  EXPECT_NE(c.message().find("fewer than"), std::string::npos) << c.message();
}

TEST(RobotInterface, WristYawIsTakenOnTheBranchNearestTheReference) {
  const double pi = std::numbers::pi;
  for (double yaw : {-3.0, -0.5, 0.0, 1.0, 3.1}) {
    const Pose p = wrist_pose(Vector3(0.1, 0.2, 0.3), yaw);
    EXPECT_NEAR(wrist_yaw(p, yaw), yaw, 1e-12);
    EXPECT_NEAR(wrist_yaw(p, yaw + 2 * pi), yaw + 2 * pi, 1e-12);
    EXPECT_NEAR(wrist_yaw(p, yaw - 4 * pi + 0.1), yaw - 4 * pi, 1e-12);
    // Rz(yaw) maps x to (cos, sin, 0): check against the closed form.
    const Vector3 x = p.orientation * Vector3::UnitX();
    EXPECT_NEAR(x.x(), std::cos(yaw), 1e-12);
    EXPECT_NEAR(x.y(), std::sin(yaw), 1e-12);
  }
  RobotState s = home_state();
  s.wrist = wrist_pose(Vector3(1, 2, 3), 3.0);
  s.fingers[2] = {0.4, 0.5};
  const HandJoints j = joints_of(s, -3.0);
  EXPECT_NEAR(j.yaw, 3.0 - 2 * pi, 1e-12);
  EXPECT_EQ(j.wrist, Vector3(1, 2, 3));
  EXPECT_EQ(j.flexion[2][1], 0.5);
}

}  // namespace
}  // namespace vtloc::control
