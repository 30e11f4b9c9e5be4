// Procedural objects against analytic volume, area and bounds; closedness and orientation.
#include "vtloc/geometry/primitives.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "test_util.h"
#include "vtloc/geometry/mesh_io.h"
#include "vtloc/geometry/mesh_ops.h"
#include "vtloc/geometry/object_library.h"

namespace vtloc::geometry {
namespace {

void expect_box(const TriangleMesh& m, double sx, double sy, double sz) {
  EXPECT_EQ(m.faces.size(), 12u);
  EXPECT_EQ(m.vertices.size(), 8u);
  EXPECT_NEAR(signed_volume(m), sx * sy * sz, 1e-15);
  EXPECT_NEAR(surface_area(m), 2 * (sx * sy + sy * sz + sx * sz), 1e-14);
  EXPECT_TRUE(is_closed_and_oriented(m));
  const Eigen::AlignedBox3d b = bounding_box(m);
  EXPECT_LT((b.sizes() - Vector3(sx, sy, sz)).norm(), 1e-15);
  EXPECT_LT(b.center().norm(), 1e-15);
  // Outward normals: each face normal points away from the centre (the face centroid side).
  for (std::size_t f = 0; f < m.faces.size(); ++f) {
    const Vector3 c =
        (m.vertices[m.faces[f][0]] + m.vertices[m.faces[f][1]] + m.vertices[m.faces[f][2]]) / 3;
    const Vector3 n = face_normal(m, f);
    EXPECT_GT(n.dot(c), 0.0);
    EXPECT_NEAR(n.cwiseAbs().maxCoeff(), 1.0, 1e-15);  // axis-aligned
  }
}

TEST(MakeBox, VolumeAreaOrientation) { expect_box(make_box(0.3, 0.2, 0.1), 0.3, 0.2, 0.1); }

TEST(MakeBox, RejectsBadSides) {
  EXPECT_THROW(make_box(0, 1, 1), std::invalid_argument);
  EXPECT_THROW(make_box(1, -1, 1), std::invalid_argument);
  EXPECT_THROW(make_box(1, 1, NAN), std::invalid_argument);
}

TEST(Presets, ThesisSizes) {
  expect_box(make_preset("thesis_box"), 0.24, 0.17, 0.055);
  expect_box(make_preset("box"), 0.24, 0.17, 0.055);
  expect_box(make_preset("rice_box"), 0.205, 0.13, 0.055);
  expect_box(make_preset("book"), 0.23, 0.178, 0.04);
  EXPECT_THROW(make_preset("teapot"), std::invalid_argument);
  EXPECT_TRUE(is_box_preset("rice_box"));
  EXPECT_FALSE(is_box_preset("bottle"));
}

// Independent volume and area of the elliptic revolution: each horizontal section is the
// inscribed n-gon of the ellipse scaled by r(z) (linear in z between rings), and each side face
// pair is a planar trapezoid.
TEST(Bottle, AnalyticVolumeAreaBounds) {
  const int n = 48;
  const double a = 0.042, b = 0.0475;
  const TriangleMesh m = make_bottle(n);
  const auto prof = bottle_profile();
  const double polygon = 0.5 * n * std::sin(2 * std::numbers::pi / n) * a * b;
  double volume = 0.0;
  for (std::size_t i = 0; i + 1 < prof.size(); ++i) {
    const double h = prof[i + 1].z - prof[i].z, r0 = prof[i].r, r1 = prof[i + 1].r;
    volume += polygon * h * (r0 * r0 + r0 * r1 + r1 * r1) / 3.0;
  }
  EXPECT_NEAR(signed_volume(m), volume, 1e-12);

  double area = polygon * (std::pow(prof.front().r, 2) + std::pow(prof.back().r, 2));
  for (int j = 0; j < n; ++j) {
    const double p0 = 2 * std::numbers::pi * j / n, p1 = 2 * std::numbers::pi * (j + 1) / n;
    const Eigen::Vector2d e(a * (std::cos(p1) - std::cos(p0)), b * (std::sin(p1) - std::sin(p0)));
    const Eigen::Vector2d mid(a * (std::cos(p0) + std::cos(p1)) / 2,
                              b * (std::sin(p0) + std::sin(p1)) / 2);
    // Distance from the axis to the chord, measured perpendicular to the chord in the plane.
    const double d = std::abs(e.x() * mid.y() - e.y() * mid.x()) / e.norm();
    for (std::size_t i = 0; i + 1 < prof.size(); ++i) {
      const double dz = prof[i + 1].z - prof[i].z, dr = prof[i + 1].r - prof[i].r;
      const double height = std::hypot(dz, dr * d);  // between the two parallel chords
      area += 0.5 * (prof[i].r + prof[i + 1].r) * e.norm() * height;
    }
  }
  EXPECT_NEAR(surface_area(m), area, 1e-12);

  EXPECT_TRUE(is_closed_and_oriented(m));
  EXPECT_GT(signed_volume(m), 0.0);
  const Eigen::AlignedBox3d box = bounding_box(m);
  EXPECT_LT((box.sizes() - Vector3(0.084, 0.095, 0.187)).norm(), 1e-12);
  EXPECT_LT(box.center().norm(), 1e-12);
  EXPECT_EQ(make_preset("bottle").faces.size(), m.faces.size());
}

TEST(ResolveObject, PresetsFilesAndErrors) {
  const TriangleMesh box = resolve_object("book", 0.46);
  EXPECT_NEAR(bounding_box(box).sizes().maxCoeff(), 0.46, 1e-15);
  EXPECT_NEAR(signed_volume(box), 0.23 * 0.178 * 0.04 * 8, 1e-12);

  const TriangleMesh el = resolve_object(test::data_mesh("elephant.off"), 0.2);
  EXPECT_NEAR(bounding_box(el).sizes().maxCoeff(), 0.2, 1e-12);
  EXPECT_LT(bounding_box(el).center().norm(), 1e-12);

  try {
    resolve_object("no_such_object");
    ADD_FAILURE();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("thesis_box"), std::string::npos) << e.what();
  }
  EXPECT_THROW(resolve_object("bottle", -1.0), std::invalid_argument);
}

TEST(MeshOps, MergedTransformedRecentred) {
  const TriangleMesh a = make_box(1, 1, 1);
  Pose p = Pose::from_euler_zyx(Vector3(3, 0, 0), 0.3, 0.2, 0.1);
  TriangleMesh two = merged(a, transformed(a, p));
  EXPECT_EQ(two.faces.size(), 24u);
  EXPECT_NEAR(signed_volume(two), 2.0, 1e-12);
  EXPECT_TRUE(is_closed_and_oriented(two));
  const Vector3 shift = recenter_bounding_box(two);
  EXPECT_LT(bounding_box(two).center().norm(), 1e-12);
  EXPECT_GT(shift.norm(), 1.0);
  TriangleMesh flipped = a;
  std::swap(flipped.faces[0][1], flipped.faces[0][2]);
  EXPECT_FALSE(is_closed_and_oriented(flipped));
}

}  // namespace
}  // namespace vtloc::geometry
