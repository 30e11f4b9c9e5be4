// Metrics against hand-computed values.
#include "vtloc/geometry/metrics.h"

#include <gtest/gtest.h>

#include <numbers>

#include "vtloc/geometry/exact_backend.h"
#include "vtloc/geometry/primitives.h"
#include "vtloc/geometry/sampling.h"

namespace vtloc::geometry {
namespace {

constexpr double kPi = std::numbers::pi;

TEST(Metrics, TranslationAndRotation) {
  const Pose a = Pose::from_euler_zyx(Vector3(1, 2, 3), 0.1, 0.2, 0.3);
  Pose b = a;
  b.position += Vector3(0.003, -0.004, 0);
  EXPECT_NEAR(translation_error(b, a), 0.005, 1e-15);
  EXPECT_NEAR(rotation_error(b, a), 0.0, 1e-12);
  const Pose c = a.oplus((Vector6() << 0, 0, 0, 0, 0.05, 0).finished());
  EXPECT_NEAR(rotation_error(c, a), 0.05, 1e-12);
}

TEST(Metrics, BoxSymmetries) {
  const SymmetryGroup g = box_symmetries();
  ASSERT_EQ(g.size(), 4u);
  // Each is a symmetry of the box: it maps the vertex set to itself.
  const TriangleMesh box = make_box(0.24, 0.17, 0.055);
  for (const auto& s : g) {
    for (const auto& v : box.vertices) {
      double best = 1.0;
      for (const auto& w : box.vertices) best = std::min(best, (s * v - w).norm());
      EXPECT_LT(best, 1e-15);
    }
  }
  const Pose truth = Pose::from_euler_zyx(Vector3::Zero(), 0.4, -0.3, 1.0);
  for (const auto& s : g) {
    Pose est = truth;
    est.orientation = truth.orientation * s *
                      Eigen::Quaterniond(Eigen::AngleAxisd(0.02, Vector3(1, 1, 0).normalized()));
    EXPECT_NEAR(symmetric_rotation_error(est, truth, g), 0.02, 1e-9);
  }
  // 90 degrees about z is not a box symmetry: error stays 90 degrees.
  Pose q = truth;
  q.orientation =
      truth.orientation * Eigen::Quaterniond(Eigen::AngleAxisd(kPi / 2, Vector3::UnitZ()));
  EXPECT_NEAR(symmetric_rotation_error(q, truth, g), kPi / 2, 1e-9);
  EXPECT_EQ(symmetries_for_object("rice_box").size(), 4u);
  EXPECT_EQ(symmetries_for_object("bottle").size(), 2u);
  EXPECT_EQ(symmetries_for_object("elephant.off").size(), 1u);
}

TEST(Metrics, AddAndAdds) {
  const TriangleMesh box = make_box(0.2, 0.1, 0.05);
  std::vector<Vector3> pts;
  for (const auto& s : sample_surface(box, 400, std::uint64_t{41})) pts.push_back(s.point);
  const Pose truth = Pose::from_euler_zyx(Vector3(0.5, 0, 0), 0.3, 0.1, -0.2);
  Pose shifted = truth;
  shifted.position += Vector3(0.0, 0.01, 0.0);
  EXPECT_NEAR(add_error(shifted, truth, pts), 0.01, 1e-12);  // pure translation
  EXPECT_LE(adds_error(shifted, truth, pts), add_error(shifted, truth, pts) + 1e-15);
  // A symmetric pose: ADD is large (points swap sides) but ADD-S is small (same shape).
  Pose flipped = truth;
  flipped.orientation = truth.orientation * box_symmetries()[3];
  EXPECT_GT(add_error(flipped, truth, pts), 0.05);
  EXPECT_LT(adds_error(flipped, truth, pts), 0.01);
  EXPECT_EQ(adds_error(truth, truth, pts), 0.0);
}

TEST(Metrics, PerformanceIndex) {
  const TriangleMesh box = make_box(0.2, 0.1, 0.05);
  const ExactBackend backend(box);
  const Pose truth = Pose::from_euler_zyx(Vector3(0.3, -0.2, 0.1), 1.0, 0.2, 0.3);
  // Points on the top face in the root frame: index 0 at the truth, 0.004 when the pose moves
  // 4 mm along the face normal (points stay over the face interior).
  std::vector<Vector3> root;
  for (double x : {-0.05, 0.0, 0.05}) {
    for (double y : {-0.02, 0.02}) root.push_back(truth.transform(Vector3(x, y, 0.025)));
  }
  EXPECT_NEAR(performance_index(backend, truth, root), 0.0, 1e-15);
  Pose up = truth;
  up.position += truth.orientation * Vector3(0, 0, 0.004);
  EXPECT_NEAR(performance_index(backend, up, root), 0.004, 1e-12);
  EXPECT_EQ(performance_index(backend, truth, {}), 0.0);
}

}  // namespace
}  // namespace vtloc::geometry
