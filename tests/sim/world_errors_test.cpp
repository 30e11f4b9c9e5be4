// The world's own error models against their definitions: the Cartesian controller's
// first-order lag (analytic step response) and Ornstein–Uhlenbeck wander (stationary spread and
// correlation), the table's friction field and stick–slip (a box under a horizontal force that
// lies between the kinetic and the static friction stays put only with stick–slip on; under a
// force above both it slides either way), the per-trial draws, and the table of named values.
#include "vtloc/sim/world_errors.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numeric>
#include <set>

#include "vtloc/sim/scenario.h"
#include "vtloc/sim/world.h"

namespace vtloc::sim {
namespace {

Scenario box_scenario() { return thesis_scenario(box_mesh(0.24, 0.17, 0.055), 0.8); }

TEST(ControllerModel, TheWristReferenceLagsACommandStepByTheTimeConstant) {
  Scenario s = box_scenario();
  s.hand.reference_lag = 0.1;
  World world(s);
  HandCommand c = world.hand_command();
  const Vector3 start = c.position.wrist;
  c.position.wrist += Vector3(0.02, 0, 0);
  world.set_hand_command(c);
  world.run_until(0.1);
  // x_ref(t) = x0 + Δ (1 − e^{−t/τ}) in exact steps of the timestep.
  const double expected = 0.02 * (1.0 - std::exp(-0.1 / 0.1));
  EXPECT_NEAR(world.servo_reference().position.wrist.x() - start.x(), expected, 1e-9);
  world.run_until(1.0);
  EXPECT_NEAR(world.servo_reference().position.wrist.x() - start.x(), 0.02, 0.02 * 1e-4);
  // Without a lag the reference is the command at once.
  World direct(box_scenario());
  direct.set_hand_command(c);
  direct.step();
  EXPECT_EQ(direct.servo_reference().position.wrist, c.position.wrist);
}

TEST(ControllerModel, TheTrackingErrorHasTheConfiguredSpreadAndCorrelation) {
  Scenario s = box_scenario();
  s.hand.tracking_error = 0.001;
  s.hand.tracking_error_time = 0.05;
  s.seed = 11;
  World world(s);
  const Vector3 command = world.hand_command().position.wrist;
  std::vector<double> e;
  for (int i = 0; i < 40000; ++i) {  // 80 s, 1600 correlation times
    world.step();
    e.push_back(world.servo_reference().position.wrist.x() - command.x());
  }
  const double mean = std::accumulate(e.begin(), e.end(), 0.0) / e.size();
  double var = 0, lagged = 0;
  const std::size_t lag = 25;  // 0.05 s: one correlation time
  for (std::size_t i = 0; i < e.size(); ++i) {
    var += (e[i] - mean) * (e[i] - mean);
    if (i + lag < e.size()) lagged += (e[i] - mean) * (e[i + lag] - mean);
  }
  var /= e.size();
  lagged /= e.size() - lag;
  EXPECT_NEAR(std::sqrt(var), 0.001, 0.0001);
  EXPECT_NEAR(lagged / var, std::exp(-1.0), 0.07);
  EXPECT_NEAR(mean, 0.0, 0.0002);
}

// A box resting on the table, pushed along root x by `force` newtons.
double slide_under_force(double friction, double static_ratio, double force) {
  Scenario s = box_scenario();
  s.table.friction = friction;
  s.table.static_friction_ratio = static_ratio;
  World world(s);
  world.run_until(0.3);  // settle
  const Vector3 start = world.object_pose().position;
  world.apply_object_force(Vector3(force, 0, 0));
  world.run_until(1.3);
  return (world.object_pose().position - start).head<2>().norm();
}

TEST(FrictionModel, StickSlipHoldsTheBoxBetweenKineticAndStaticFriction) {
  const double weight = 0.8 * 9.81;
  // μ_k m g = 2.35 N < 2.7 N < μ_s m g = 3.06 N.
  EXPECT_GT(slide_under_force(0.3, 1.0, 2.7), 0.05);            // kinetic only: it slides
  EXPECT_LT(slide_under_force(0.3, 1.3, 2.7), 0.002);           // static friction holds it
  EXPECT_GT(slide_under_force(0.3, 1.3, 0.45 * weight), 0.05);  // above both: it slides
  // Low friction slips, high friction holds, under the same push.
  EXPECT_GT(slide_under_force(0.1, 1.0, 1.5), 0.05);
  EXPECT_LT(slide_under_force(0.5, 1.0, 1.5), 0.002);
}

TEST(FrictionModel, TheFieldVariesAlongTheTableWithTheConfiguredSpread) {
  Scenario s = box_scenario();
  s.table.friction = 0.3;
  s.table.friction_variation = 0.2;
  s.table.friction_length = 0.05;
  s.seed = 5;
  World world(s);
  world.run_until(0.2);
  const double at_rest = world.table_friction();
  EXPECT_GT(at_rest, 0.0);
  // Sliding the box along the table visits the field: the coefficient changes, by a spread of
  // about 20 % of the mean.
  world.apply_object_force(Vector3(0, 4.5, 0));
  std::vector<double> mu;
  for (int i = 0; i < 500; ++i) {
    world.step(2);
    mu.push_back(world.table_friction());
  }
  const double mean = std::accumulate(mu.begin(), mu.end(), 0.0) / mu.size();
  double var = 0;
  for (double m : mu) var += (m - mean) * (m - mean);
  const double spread = std::sqrt(var / mu.size()) / 0.3;
  EXPECT_GT(spread, 0.05);
  EXPECT_LT(spread, 0.5);
  EXPECT_NEAR(mean, 0.3, 0.15);
}

TEST(WorldErrors, PerTrialFrictionIsDrawnFromTheSeedWithinItsRange) {
  const WorldErrors robot = WorldErrors::robot();
  std::set<double> tables;
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    Scenario s = box_scenario();
    apply_world_errors(robot, seed, s);
    EXPECT_GE(s.table.friction, robot.table_friction_min);
    EXPECT_LE(s.table.friction, robot.table_friction_max);
    EXPECT_GE(s.hand.fingertip_friction, robot.finger_friction_min);
    EXPECT_LE(s.hand.fingertip_friction, robot.finger_friction_max);
    EXPECT_EQ(s.object.friction, s.hand.fingertip_friction);
    tables.insert(s.table.friction);
    Scenario again = box_scenario();
    apply_world_errors(robot, seed, again);
    EXPECT_EQ(again.table.friction, s.table.friction);  // the same seed, the same trial
  }
  EXPECT_EQ(tables.size(), 20u);
  // The ideal world is the thesis scene as it was.
  Scenario ideal = box_scenario();
  apply_world_errors(WorldErrors::ideal(), 3, ideal);
  EXPECT_EQ(ideal.table.friction, 0.1);
  EXPECT_EQ(ideal.hand.fingertip_friction, 1.0);
  EXPECT_EQ(ideal.hand.reference_lag, 0.0);
}

TEST(WorldErrors, CategoriesTurnOnOnlyTheirOwnValues) {
  const WorldErrors ideal = WorldErrors::ideal();
  const WorldErrors robot = WorldErrors::robot();
  for (ErrorCategory c : kErrorCategories) {
    const WorldErrors only = WorldErrors::only({c});
    int differing = 0;
    for (const auto& k : world_error_keys()) {
      const double v = get_world_error(only, k.name);
      if (k.category == c) {
        differing += v != get_world_error(ideal, k.name);
        if (c != ErrorCategory::extrinsics) {
          EXPECT_EQ(v, get_world_error(robot, k.name)) << k.name;
        }
      } else {
        EXPECT_EQ(v, get_world_error(ideal, k.name)) << to_string(c) << ": " << k.name;
      }
    }
    EXPECT_GT(differing, 0) << to_string(c);
  }
  // The robot preset leaves the extrinsics exact.
  EXPECT_EQ(robot.camera_extrinsics_position, 0.0);
  EXPECT_EQ(robot.camera_extrinsics_rotation, 0.0);
  EXPECT_TRUE(robot.encoders_on());
  EXPECT_FALSE(ideal.encoders_on());
}

TEST(WorldErrors, NamedValuesRoundTripAndBadOnesAreRefusedWithTheKey) {
  WorldErrors e = WorldErrors::ideal();
  for (const auto& k : world_error_keys()) {
    const std::string name = k.name;
    const double v = name == "camera_model" ? 1.0 : name == "static_friction_ratio" ? 1.25 : 0.25;
    set_world_error(e, k.name, v);
    EXPECT_EQ(get_world_error(e, k.name), v) << k.name;
  }
  EXPECT_NEAR(e.camera_extrinsics_rotation, 0.25 * std::acos(-1.0) / 180, 1e-15);
  EXPECT_EQ(e.encoders.delay, 0.25);
  auto message = [](const std::string& key, double value) {
    WorldErrors x;
    try {
      set_world_error(x, key, value);
    } catch (const std::invalid_argument& err) {
      return std::string(err.what());
    }
    return std::string();
  };
  EXPECT_NE(message("skin_mis", 0.1).find("unknown world error 'skin_mis'"), std::string::npos);
  EXPECT_NE(message("skin_miss", 1.5).find("skin_miss must be in [0, 1]"), std::string::npos);
  EXPECT_NE(message("encoder_delay", -1).find("encoder_delay must be >= 0"), std::string::npos);
  EXPECT_NE(message("static_friction_ratio", 0.5).find("must be >= 1"), std::string::npos);
  EXPECT_NE(message("camera_holes", std::nan("")).find("must be finite"), std::string::npos);
  WorldErrors inverted = WorldErrors::robot();
  inverted.table_friction_max = 0.1;
  EXPECT_THROW(inverted.validate(), std::invalid_argument);
  EXPECT_THROW(error_category_from_string("encoder"), std::invalid_argument);
}

}  // namespace
}  // namespace vtloc::sim
