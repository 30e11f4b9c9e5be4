// The simulated encoders against their definitions: quantisation (readings on the step's
// lattice, within half a step of the truth), noise (spread), the delay (a moving wrist read at t
// reports where it was at t − delay), the offset both ways, and the robot's velocity scale error
// (the reported velocity is (1 + s) times the encoders' finite difference; the positions are not
// scaled).
#include "vtloc/robot/simulated_encoders.h"

#include <gtest/gtest.h>

#include <cmath>
#include <map>

#include "vtloc/robot/simulated_robot_loop.h"
#include "vtloc/sim/scenario.h"

namespace vtloc::robot {
namespace {

using geometry::Vector3;

sim::Scenario scenario() { return sim::thesis_scenario(sim::box_mesh(0.24, 0.17, 0.055)); }

/// Moves the hand along root y at 0.05 m/s (position and feed-forward).
void move(sim::World& world, double t) {
  sim::HandCommand c = world.hand_command();
  c.wrist_velocity = {0, 0.05, 0};
  c.position.wrist = sim::home_joints().wrist + Vector3(0, 0.05 * t, 0);
  world.set_hand_command(c);
}

TEST(SimulatedEncoders, QuantisedReadingsLieOnTheStepLatticeWithinHalfAStep) {
  sim::World world(scenario());
  sim::EncoderErrors e;
  e.position_step = 0.0005;
  e.yaw_step = 0.0015;
  SimulatedEncoders enc({}, e, 1);
  for (int k = 0; k < 100; ++k) {
    move(world, world.time());
    world.step(5);
    enc.update(world);
    const sim::HandJoints q = world.hand_joints();
    for (int i = 0; i < 3; ++i) {
      const double r = enc.reading().wrist[i];
      EXPECT_NEAR(r / 0.0005, std::round(r / 0.0005), 1e-6);
      EXPECT_LE(std::abs(r - q.wrist[i]), 0.00025 + 1e-12);
    }
    EXPECT_LE(std::abs(enc.reading().yaw - q.yaw), 0.00075 + 1e-12);
  }
}

TEST(SimulatedEncoders, NoiseHasTheConfiguredSpread) {
  sim::World world(scenario());
  sim::EncoderErrors e;
  e.position_noise = 0.0002;
  e.yaw_noise = 0.001;
  SimulatedEncoders enc({}, e, 4);
  double sum = 0, sum_yaw = 0;
  const int n = 3000;
  for (int k = 0; k < n; ++k) {
    enc.update(world);  // the hand at rest: the same joints every time
    sum += (enc.reading().wrist - world.hand_joints().wrist).squaredNorm();
    sum_yaw += std::pow(enc.reading().yaw - world.hand_joints().yaw, 2);
  }
  EXPECT_NEAR(std::sqrt(sum / (3 * n)), 0.0002, 0.00001);
  EXPECT_NEAR(std::sqrt(sum_yaw / n), 0.001, 0.00005);
}

TEST(SimulatedEncoders, ADelayedReadingReportsTheJointsOfThePast) {
  sim::World world(scenario());
  sim::EncoderErrors e;
  e.delay = 0.03;
  sim::HandJoints offset;
  offset.wrist = {0.001, 0, 0};
  SimulatedEncoders enc(offset, e, 1);
  std::map<long, Vector3> truth;  // by time in control periods
  for (int k = 0; k <= 200; ++k) {
    move(world, world.time());
    if (k > 0) world.step(5);  // 10 ms
    enc.update(world);
    truth[k] = world.hand_joints().wrist;
    if (k >= 3) {
      // 30 ms = 3 periods ago, plus the offset.
      EXPECT_LT((enc.reading().wrist - (truth[k - 3] + offset.wrist)).norm(), 1e-12) << k;
    }
  }
  // The hand moved, so the delay mattered.
  EXPECT_GT((truth[200] - truth[197]).norm(), 0.001);
  // A command for the encoders asks the servos for the truth: the offset comes off.
  sim::HandJoints target = enc.reading();
  EXPECT_LT((enc.joint_targets(target).wrist - (target.wrist - offset.wrist)).norm(), 1e-15);
}

TEST(SimulatedRobot, TheReportedVelocityCarriesTheScaleErrorAndThePositionsDoNot) {
  sim::World world(scenario());
  sim::EncoderErrors e;
  e.velocity_scale_error = 0.05;
  SimulatedRobot robot(world, {}, e, 1);
  sim::World reference_world(scenario());
  SimulatedRobot reference(reference_world, {}, {}, 1);
  for (int k = 0; k < 50; ++k) {
    move(world, world.time());
    move(reference_world, reference_world.time());
    robot.advance(0.01);
    reference.advance(0.01);
  }
  const auto& s = robot.state();
  const auto& r = reference.state();
  EXPECT_LT((s.wrist.position - r.wrist.position).norm(), 1e-12);
  EXPECT_GT(r.linear_velocity.norm(), 0.04);
  EXPECT_LT((s.linear_velocity - 1.05 * r.linear_velocity).norm(), 1e-9);
}

}  // namespace
}  // namespace vtloc::robot
