// apply_motion (f(x, u) = displacement * x) on a rotated object, against poses computed by hand:
// the displacement is in the root frame, so an object turned 90° about x still moves along the
// root axes, and a rotation about a pivot moves the object's origin around that pivot. Applying
// it in the object frame (x * displacement) gives different numbers in every case below.
#include "vtloc/mupf/motion_model.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace vtloc;

namespace {

// The object: at (1, 2, 0.5), turned 90° about the root x axis. Its columns (object axes in the
// root frame) are x = (1, 0, 0), y = (0, 0, 1), z = (0, −1, 0).
geometry::Pose rotated_object() {
  geometry::Pose x;
  x.position = {1.0, 2.0, 0.5};
  x.orientation = Eigen::Quaterniond(std::sqrt(0.5), std::sqrt(0.5), 0.0, 0.0);
  return x;
}

geometry::Matrix3 matrix(const double (&m)[3][3]) {
  geometry::Matrix3 r;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) r(i, j) = m[i][j];
  return r;
}

void expect_pose(const geometry::Pose& got, const geometry::Vector3& position,
                 const geometry::Matrix3& rotation) {
  EXPECT_LT((got.position - position).norm(), 1e-12)
      << "got (" << got.position.transpose() << "), want (" << position.transpose() << ")";
  EXPECT_LT((got.orientation.toRotationMatrix() - rotation).norm(), 1e-12)
      << "got\n"
      << got.orientation.toRotationMatrix() << "\nwant\n"
      << rotation;
}

}  // namespace

TEST(ApplyMotion, TranslationIsAlongTheRootAxesForARotatedObject) {
  mupf::MotionInput u;
  u.displacement.position = {0.0, 0.1,
                             0.0};  // 10 cm along root y (object −z would be (0, 0, −0.1))
  const geometry::Pose moved = mupf::apply_motion(rotated_object(), u);
  expect_pose(moved, {1.0, 2.1, 0.5}, matrix({{1, 0, 0}, {0, 0, -1}, {0, 1, 0}}));
}

TEST(ApplyMotion, RotationAboutAPivotThenTranslation) {
  // 90° about root z through the pivot (1, 0, 0), then 0.2 m up:
  //   position: p − c = (0, 2, 0.5) → Rz(90°) → (−2, 0, 0.5) → + c + t = (−1, 0, 0.7);
  //   orientation: Rz(90°)·Rx(90°) = [[0 0 1] [1 0 0] [0 1 0]] (object x → root y, y → z, z → x).
  mupf::MotionInput u;
  u.displacement = mupf::rigid_motion({0.0, 0.0, 0.2}, {0.0, 0.0, M_PI / 2}, {1.0, 0.0, 0.0});
  const geometry::Pose moved = mupf::apply_motion(rotated_object(), u);
  expect_pose(moved, {-1.0, 0.0, 0.7}, matrix({{0, 0, 1}, {1, 0, 0}, {0, 1, 0}}));
}

TEST(ApplyMotion, HandWrittenDisplacementAboutAnotherAxis) {
  // A displacement written out directly (not via rigid_motion): rotate 90° about root y, then
  // translate by (0.3, 0, 0). Ry(90°) = [[0 0 1] [0 1 0] [−1 0 0]].
  //   position: Ry·(1, 2, 0.5) + (0.3, 0, 0) = (0.5, 2, −1) + (0.3, 0, 0) = (0.8, 2, −1);
  //   orientation: Ry(90°)·Rx(90°) = [[0 1 0] [0 0 −1] [−1 0 0]].
  mupf::MotionInput u;
  u.displacement.position = {0.3, 0.0, 0.0};
  u.displacement.orientation = Eigen::Quaterniond(std::sqrt(0.5), 0.0, std::sqrt(0.5), 0.0);
  const geometry::Pose moved = mupf::apply_motion(rotated_object(), u);
  expect_pose(moved, {0.8, 2.0, -1.0}, matrix({{0, 1, 0}, {0, 0, -1}, {-1, 0, 0}}));
}

TEST(ApplyMotion, IdentityLeavesThePoseAlone) {
  const geometry::Pose moved = mupf::apply_motion(rotated_object(), mupf::MotionInput{});
  expect_pose(moved, rotated_object().position, rotated_object().orientation.toRotationMatrix());
}
