// Surface sampling: area weighting (binomial bounds), uniformity inside triangles, visibility
// (back faces, occlusion by a second box) checked with analytic geometry.
#include "vtloc/geometry/sampling.h"

#include <gtest/gtest.h>

#include <cmath>

#include "vtloc/geometry/mesh_ops.h"
#include "vtloc/geometry/primitives.h"

namespace vtloc::geometry {
namespace {

// Index 0..5 of the box side containing p: +x, -x, +y, -y, +z, -z.
int box_side(const Vector3& p, const Vector3& half) {
  const Vector3 r = p.cwiseAbs().cwiseQuotient(half);
  int k = 0;
  r.maxCoeff(&k);
  return 2 * k + (p[k] < 0 ? 1 : 0);
}

TEST(SampleSurface, AreaWeightedFaceCounts) {
  const Vector3 size(0.3, 0.2, 0.05);
  const TriangleMesh box = make_box(size.x(), size.y(), size.z());
  const std::size_t n = 60000;
  const auto samples = sample_surface(box, n, std::uint64_t{31});
  ASSERT_EQ(samples.size(), n);
  const double area = surface_area(box);
  std::array<int, 6> counts{};
  for (const auto& s : samples) {
    const int side = box_side(s.point, size / 2);
    ++counts[side];
    // On the surface and with the right outward normal.
    EXPECT_NEAR(std::abs(s.point[side / 2]), size[side / 2] / 2, 1e-12);
    EXPECT_NEAR(s.normal[side / 2], side % 2 ? -1.0 : 1.0, 1e-12);
  }
  double chi2 = 0.0;
  for (int side = 0; side < 6; ++side) {
    const int k = side / 2;
    const double face = size[(k + 1) % 3] * size[(k + 2) % 3];
    const double p = face / area, expected = n * p;
    // Each count is binomial: 5 sigma bound.
    EXPECT_NEAR(counts[side], expected, 5 * std::sqrt(n * p * (1 - p))) << side;
    chi2 += (counts[side] - expected) * (counts[side] - expected) / expected;
  }
  EXPECT_LT(chi2, 25.0);  // 5 dof: P(chi2 > 25) ~ 1e-4
}

TEST(SampleSurface, UniformInsideTriangle) {
  TriangleMesh tri;
  tri.vertices = {Vector3(0, 0, 0), Vector3(1, 0, 0), Vector3(0, 1, 0)};
  tri.faces = {{0, 1, 2}};
  const std::size_t n = 40000;
  const auto s = sample_surface(tri, n, std::uint64_t{32});
  // Uniform density on the triangle: mean = centroid (1/3, 1/3), E[x^2] = 1/6, and the
  // fraction in the sub-triangle x + y < 1/2 is 1/4.
  double mx = 0, my = 0, mxx = 0;
  int small = 0;
  for (const auto& p : s) {
    mx += p.point.x();
    my += p.point.y();
    mxx += p.point.x() * p.point.x();
    small += p.point.x() + p.point.y() < 0.5;
    EXPECT_GE(p.point.x(), 0);
    EXPECT_GE(p.point.y(), 0);
    EXPECT_LE(p.point.x() + p.point.y(), 1 + 1e-12);
  }
  EXPECT_NEAR(mx / n, 1.0 / 3, 5 * std::sqrt(1.0 / 18 / n));  // var(x) = 1/18
  EXPECT_NEAR(my / n, 1.0 / 3, 5 * std::sqrt(1.0 / 18 / n));
  EXPECT_NEAR(mxx / n, 1.0 / 6, 0.005);
  EXPECT_NEAR(static_cast<double>(small) / n, 0.25, 5 * std::sqrt(0.25 * 0.75 / n));
}

TEST(SampleSurface, SameSeedSameSamples) {
  const TriangleMesh b = make_bottle(16);
  const auto a = sample_surface(b, 100, std::uint64_t{7});
  const auto c = sample_surface(b, 100, std::uint64_t{7});
  for (std::size_t i = 0; i < a.size(); ++i) EXPECT_EQ(a[i].point, c[i].point);
}

TEST(SampleVisible, BoxSeenFromPlusXIsh) {
  const Vector3 size(0.24, 0.17, 0.055);
  const RayCaster caster(make_box(size.x(), size.y(), size.z()));
  const Vector3 view(0.8, 0.3, 0.2);
  std::mt19937_64 rng(33);
  const auto s = sample_visible(caster, view, 3000, rng);
  ASSERT_EQ(s.size(), 3000u);
  std::array<int, 6> counts{};
  for (const auto& p : s) {
    ++counts[box_side(p.point, size / 2)];
    EXPECT_GT(p.normal.dot(view - p.point), 0.0);
  }
  EXPECT_GT(counts[0], 0);  // +x
  EXPECT_GT(counts[2], 0);  // +y
  EXPECT_GT(counts[4], 0);  // +z
  EXPECT_EQ(counts[1], 0);  // far faces never
  EXPECT_EQ(counts[3], 0);
  EXPECT_EQ(counts[5], 0);

  // Straight along +x only the +x face faces the viewpoint.
  const auto front = sample_visible(caster, Vector3(1.0, 0, 0), 500, rng);
  ASSERT_EQ(front.size(), 500u);
  for (const auto& p : front) EXPECT_EQ(box_side(p.point, size / 2), 0);
}

// Does the segment a->b pass through the axis-aligned box [lo, hi]? (slab method)
bool segment_hits_box(const Vector3& a, const Vector3& b, const Vector3& lo, const Vector3& hi) {
  double t0 = 0.0, t1 = 1.0;
  const Vector3 d = b - a;
  for (int k = 0; k < 3; ++k) {
    if (std::abs(d[k]) < 1e-300) {
      if (a[k] < lo[k] || a[k] > hi[k]) return false;
      continue;
    }
    double ta = (lo[k] - a[k]) / d[k], tb = (hi[k] - a[k]) / d[k];
    if (ta > tb) std::swap(ta, tb);
    t0 = std::max(t0, ta);
    t1 = std::min(t1, tb);
  }
  return t0 <= t1;
}

TEST(SampleVisible, NearBoxOccludesFarBox) {
  // Far box (1 x 1 x 1) at the origin, near box (0.3 x 0.3 x 0.3) at x = 1, viewpoint x = 3.
  const TriangleMesh far = make_box(1, 1, 1);
  Pose shift;
  shift.position = Vector3(1.0, 0, 0);
  const TriangleMesh scene = merged(far, transformed(make_box(0.3, 0.3, 0.3), shift));
  const RayCaster caster(scene);
  const Vector3 view(3.0, 0.0, 0.0);
  const Vector3 lo(0.85, -0.15, -0.15), hi(1.15, 0.15, 0.15);
  std::mt19937_64 rng(34);
  const auto s = sample_visible(caster, view, 4000, rng);
  ASSERT_EQ(s.size(), 4000u);
  int on_far = 0, on_near = 0;
  for (const auto& p : s) {
    if (p.point.x() < 0.6) {
      ++on_far;
      EXPECT_NEAR(p.point.x(), 0.5, 1e-12);  // only the far box's +x face can be seen
      EXPECT_FALSE(segment_hits_box(view, p.point, lo, hi)) << p.point.transpose();
    } else {
      ++on_near;
    }
  }
  // The shadow of the near box on the far face (x = 0.5) is a square of side 0.3 * 2.5/1.85
  // ~ 0.405 (projected from x = 3 through the near box's front face at x = 1.15): so the far
  // face keeps ~ 1 - 0.164 of its area. Both boxes contribute.
  EXPECT_GT(on_far, 2000);
  EXPECT_GT(on_near, 50);
  // And the shadow is really sampled-empty: no far sample inside the projected square.
  for (const auto& p : s) {
    if (p.point.x() < 0.6) {
      EXPECT_FALSE(std::abs(p.point.y()) < 0.2 && std::abs(p.point.z()) < 0.2);
    }
  }
}

TEST(SampleVisible, ViewpointInsideSeesNothing) {
  const RayCaster caster(make_box(1, 1, 1));
  std::mt19937_64 rng(35);
  EXPECT_TRUE(sample_visible(caster, Vector3::Zero(), 10, rng).empty());
}

}  // namespace
}  // namespace vtloc::geometry
