// Inside/outside signs of closed meshes whose faces cross each other (libcgal-demo's cow, two
// overlapping boxes merged into one mesh): detected at construction and signed by winding
// numbers, against brute-force signed ray crossings and analytic facts.
#include <gtest/gtest.h>

#include <random>

#include "brute_force.h"
#include "test_util.h"
#include "vtloc/geometry/exact_backend.h"
#include "vtloc/geometry/mesh_ops.h"
#include "vtloc/geometry/object_library.h"
#include "vtloc/geometry/primitives.h"

namespace vtloc::geometry {
namespace {

TriangleMesh cow() { return resolve_object(test::data_mesh("cow.off"), 0.2); }

// Box A = [-0.1, 0.1] x [-0.05, 0.05] x [-0.03, 0.03] and box B, A shifted by (0.06, 0.03,
// 0.02): one closed, consistently oriented mesh whose faces cross.
const Vector3 kHalf(0.1, 0.05, 0.03), kShift(0.06, 0.03, 0.02);
TriangleMesh overlapping_boxes() {
  const TriangleMesh a = make_box(2 * kHalf.x(), 2 * kHalf.y(), 2 * kHalf.z());
  return merged(a, transformed(a, Pose{kShift, Eigen::Quaterniond::Identity()}));
}
bool in_box(const Vector3& q, const Vector3& centre) {
  return ((q - centre).cwiseAbs() - kHalf).maxCoeff() < 0.0;
}

TEST(MeshSign, SelfIntersectionDetectedAtConstruction) {
  const ExactBackend c(cow());
  EXPECT_TRUE(c.is_closed());
  EXPECT_TRUE(c.self_intersecting());
  EXPECT_EQ(c.sign_rule(), SignRule::winding_number);
  const ExactBackend boxes(overlapping_boxes());
  EXPECT_TRUE(boxes.is_closed());
  EXPECT_TRUE(boxes.self_intersecting());
  const ExactBackend box(make_box(0.24, 0.17, 0.055));
  EXPECT_FALSE(box.self_intersecting());
  EXPECT_EQ(box.sign_rule(), SignRule::pseudo_normals);
  TriangleMesh open = make_box(1, 1, 1);
  open.faces.pop_back();
  const ExactBackend o(open);
  EXPECT_EQ(o.sign_rule(), SignRule::none);
  EXPECT_THROW(o.winding_number(Vector3::Zero()), std::logic_error);
}

// Issue 12: with pseudo-normals, 16 of 41,177 lattice points (4 mm, 2 cm around the cow's box)
// that lie outside the bounding box came out negative. Outside the box of a closed surface
// nothing is inside.
TEST(MeshSign, CowPositiveOutsideItsBoundingBox) {
  const ExactBackend backend(cow());
  const Eigen::AlignedBox3d box = bounding_box(backend.mesh());
  int outside = 0, negative = 0;
  const double step = 0.004, margin = 0.02;
  const Vector3 lo = box.min().array() - margin, hi = box.max().array() + margin;
  for (double x = lo.x(); x <= hi.x() + 1e-12; x += step) {
    for (double y = lo.y(); y <= hi.y() + 1e-12; y += step) {
      for (double z = lo.z(); z <= hi.z() + 1e-12; z += step) {
        const Vector3 q(x, y, z);
        if (box.contains(q)) continue;
        ++outside;
        if (backend.signed_distance(q) < 0.0) ++negative;
      }
    }
  }
  EXPECT_GT(outside, 40000);
  EXPECT_EQ(negative, 0) << "of " << outside;
}

// Inside the box: the sign follows brute-force signed ray crossings over all faces.
TEST(MeshSign, CowSignMatchesBruteForceWinding) {
  const ExactBackend backend(cow());
  const Eigen::AlignedBox3d box = bounding_box(backend.mesh());
  std::mt19937_64 rng(31);
  int checked = 0, inside = 0;
  for (int i = 0; i < 150; ++i) {
    Vector3 q;
    for (int k = 0; k < 3; ++k)
      q[k] = std::uniform_real_distribution<double>(box.min()[k], box.max()[k])(rng);
    const auto w = test::brute_winding(backend.mesh(), q);
    if (!w) continue;
    ++checked;
    inside += *w != 0;
    EXPECT_EQ(backend.winding_number(q), *w) << q.transpose();
    EXPECT_EQ(backend.signed_distance(q) < 0.0, *w != 0) << q.transpose();
  }
  EXPECT_GT(checked, 140);
  EXPECT_GT(inside, 20);
}

// Two overlapping boxes: inside is the union, and |s| is the distance to the nearest face
// (internal ones included). Axis-aligned faces make rays along x graze edges: the row routine's
// fallback is exercised too.
TEST(MeshSign, OverlappingBoxesAnalytic) {
  const TriangleMesh m = overlapping_boxes();
  const ExactBackend backend(m);
  std::mt19937_64 rng(32);
  std::uniform_real_distribution<double> u(-0.15, 0.2);
  int inside = 0;
  for (int i = 0; i < 3000; ++i) {
    const Vector3 q(u(rng), u(rng) * 0.6, u(rng) * 0.4);
    const bool in = in_box(q, Vector3::Zero()) || in_box(q, kShift);
    inside += in;
    const double s = backend.signed_distance(q);
    EXPECT_EQ(s < 0.0, in) << q.transpose();
    EXPECT_NEAR(std::abs(s), std::sqrt(test::brute_closest(m, q).second), 1e-12);
  }
  EXPECT_GT(inside, 300);
  // Rows along x on the faces' planes and through their edges, against one query per point.
  for (const Vector3& start : {Vector3(-0.2, 0.05, 0.03), Vector3(-0.2, 0.0, 0.05),
                               Vector3(-0.2, 0.01, 0.0), Vector3(-0.2, -0.05, -0.03)}) {
    std::vector<int> row(100);
    backend.winding_numbers_along_x(start, 0.0041, row);
    for (std::size_t i = 0; i < row.size(); ++i) {
      const Vector3 q = start + 0.0041 * static_cast<double>(i) * Vector3::UnitX();
      if (std::sqrt(backend.squared_distance(q)) < 1e-9) continue;  // on the surface
      EXPECT_EQ(row[i] != 0, in_box(q, Vector3::Zero()) || in_box(q, kShift)) << q.transpose();
    }
  }
}

}  // namespace
}  // namespace vtloc::geometry
