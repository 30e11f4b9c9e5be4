// Input integration (zero-order hold, skipped steps, rotation about a pivot) and the memory.
#include <gtest/gtest.h>

#include "vtloc/mupf/measurement_memory.h"
#include "vtloc/mupf/motion_model.h"

using namespace vtloc;

TEST(InputAccumulator, ZeroOrderHoldAccumulatesAcrossSkippedSteps) {
  mupf::InputAccumulator acc;
  acc.set_velocity({0.1, 0.0, -0.2});
  acc.advance(0.01);
  acc.advance(0.02);  // a skipped step: no take() in between
  acc.set_velocity({0.0, 0.3, 0.0});
  acc.advance(0.05);
  const mupf::MotionInput u = acc.take();
  EXPECT_NEAR(u.dt, 0.08, 1e-15);
  EXPECT_LT((u.displacement.position - geometry::Vector3(0.003, 0.015, -0.006)).norm(), 1e-15);
  EXPECT_NEAR(
      geometry::rotation_angle_between(u.displacement.orientation, Eigen::Quaterniond::Identity()),
      0.0, 1e-15);
  const mupf::MotionInput empty = acc.take();  // reset after take
  EXPECT_EQ(empty.dt, 0.0);
  EXPECT_THROW(acc.advance(-1.0), std::invalid_argument);
}

TEST(InputAccumulator, AngularVelocityRotatesAboutThePivot) {
  mupf::InputAccumulator acc;
  const geometry::Vector3 pivot(1.0, 0.0, 0.0);
  acc.set_velocity(geometry::Vector3::Zero(), {0.0, 0.0, M_PI / 2}, pivot);
  for (int i = 0; i < 100; ++i) acc.advance(0.01);  // 1 s at 90°/s about z through the pivot
  const mupf::MotionInput u = acc.take();
  geometry::Pose object;  // object at the origin, identity orientation
  const geometry::Pose moved = mupf::apply_motion(object, u);
  EXPECT_LT((moved.position - geometry::Vector3(1.0, -1.0, 0.0)).norm(), 1e-12);
  EXPECT_NEAR(moved.euler_zyx()[0], M_PI / 2, 1e-12);
  EXPECT_LT((u.displacement.transform(pivot) - pivot).norm(), 1e-12);  // the pivot stays put
}

TEST(MeasurementMemory, BoundedAndMotionCompensated) {
  mupf::MeasurementMemory mem(mupf::MemoryMode::motion_compensated, 3);
  for (int k = 0; k < 5; ++k) mem.push({geometry::Vector3(k, 0, 0)}, mupf::Modality::tactile);
  ASSERT_EQ(mem.past().size(), 2u);  // W − 1 past sets
  EXPECT_EQ(mem.past().front().points[0].x(), 3.0);
  geometry::Pose shift;
  shift.position = {0, 0.5, 0};
  mem.apply_motion(shift);
  EXPECT_EQ(mem.past().back().points[0], geometry::Vector3(4, 0.5, 0));
  mupf::MeasurementMemory fixed(mupf::MemoryMode::static_object, 3);
  fixed.push({geometry::Vector3(1, 0, 0)}, mupf::Modality::visual);
  fixed.apply_motion(shift);
  EXPECT_EQ(fixed.past().back().points[0], geometry::Vector3(1, 0, 0));
  mupf::MeasurementMemory off(mupf::MemoryMode::off, 3);
  off.push({geometry::Vector3(1, 0, 0)}, mupf::Modality::visual);
  EXPECT_TRUE(off.past().empty());
  EXPECT_THROW(mupf::MeasurementMemory(mupf::MemoryMode::static_object, 0), std::invalid_argument);
}
