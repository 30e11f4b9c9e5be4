// Mesh loading/saving: real libcgal-demo meshes, every supported format, and broken files.
#include "vtloc/geometry/mesh_io.h"

#include <gtest/gtest.h>

#include <cmath>

#include "test_util.h"
#include "vtloc/geometry/mesh_ops.h"
#include "vtloc/geometry/primitives.h"

namespace vtloc::geometry {
namespace {

using test::data_mesh;
using test::TempDir;

// Counts the "v" lines of an OFF header independently of assimp.
std::pair<std::size_t, std::size_t> off_header_counts(const std::string& path) {
  std::ifstream in(path);
  std::string magic;
  std::size_t nv = 0, nf = 0;
  in >> magic >> nv >> nf;
  return {nv, nf};
}

void expect_load_error(const std::string& path, const std::string& fragment) {
  try {
    load_mesh(path);
    ADD_FAILURE() << "no error for " << path;
  } catch (const std::runtime_error& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find(path), std::string::npos) << msg;
    EXPECT_NE(msg.find(fragment), std::string::npos) << msg;
  }
}

TEST(LoadMesh, CgalDemoMeshesKeepTheirTopology) {
  for (const char* name : {"elephant.off", "bunny00.off", "sphere.off"}) {
    const std::string path = data_mesh(name);
    const auto [nv, nf] = off_header_counts(path);
    ASSERT_GT(nf, 0u) << path;
    const TriangleMesh m = load_mesh(path);
    EXPECT_EQ(m.faces.size(), nf) << name;  // no face lost (these have no degenerate faces)
    EXPECT_LE(m.vertices.size(), nv) << name;
    EXPECT_GT(surface_area(m), 0.0);
  }
}

TEST(LoadMesh, ElephantIsClosedAndPositive) {
  const TriangleMesh m = load_mesh(data_mesh("elephant.off"));
  EXPECT_TRUE(is_closed_and_oriented(m));
  EXPECT_GT(signed_volume(m), 0.0);
}

TEST(LoadMesh, ScaleRescaleRecenter) {
  const std::string path = data_mesh("elephant.off");
  const TriangleMesh raw = load_mesh(path);
  const Eigen::AlignedBox3d box = bounding_box(raw);

  MeshLoadOptions scaled;
  scaled.scale = 2.0;
  EXPECT_NEAR(bounding_box(load_mesh(path, scaled)).sizes().maxCoeff(),
              2.0 * box.sizes().maxCoeff(), 1e-9);

  MeshLoadOptions opt;
  opt.largest_dimension = 0.15;
  opt.recenter = true;
  const TriangleMesh m = load_mesh(path, opt);
  const Eigen::AlignedBox3d b = bounding_box(m);
  EXPECT_NEAR(b.sizes().maxCoeff(), 0.15, 1e-12);
  EXPECT_LT(b.center().norm(), 1e-12);
  // Shape preserved: aspect ratios unchanged.
  const Vector3 r0 = box.sizes() / box.sizes().maxCoeff();
  const Vector3 r1 = b.sizes() / 0.15;
  EXPECT_LT((r0 - r1).norm(), 1e-9);
}

TEST(LoadMesh, AllFormatsGiveTheSameBox) {
  TempDir dir;
  const std::string off = dir.file("b.off",
                                   "OFF\n8 6 0\n"
                                   "0 0 0\n1 0 0\n1 1 0\n0 1 0\n0 0 1\n1 0 1\n1 1 1\n0 1 1\n"
                                   "4 0 3 2 1\n4 4 5 6 7\n4 0 1 5 4\n4 2 3 7 6\n4 1 2 6 5\n"
                                   "4 0 4 7 3\n");
  const std::string obj = dir.file("b.obj",
                                   "# unit cube with quads\n"
                                   "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\n"
                                   "v 0 0 1\nv 1 0 1\nv 1 1 1\nv 0 1 1\n"
                                   "f 1 4 3 2\nf 5 6 7 8\nf 1 2 6 5\nf 3 4 8 7\nf 2 3 7 6\n"
                                   "f 1 5 8 4\n");
  const std::string ply = dir.file("b.ply",
                                   "ply\nformat ascii 1.0\nelement vertex 8\n"
                                   "property float x\nproperty float y\nproperty float z\n"
                                   "element face 6\nproperty list uchar int vertex_indices\n"
                                   "end_header\n"
                                   "0 0 0\n1 0 0\n1 1 0\n0 1 0\n0 0 1\n1 0 1\n1 1 1\n0 1 1\n"
                                   "4 0 3 2 1\n4 4 5 6 7\n4 0 1 5 4\n4 2 3 7 6\n4 1 2 6 5\n"
                                   "4 0 4 7 3\n");
  // ASCII STL written from our own box: one facet per triangle, vertices not shared.
  const TriangleMesh box = make_box(1, 1, 1);
  std::string stl = "solid cube\n";
  for (std::size_t f = 0; f < box.faces.size(); ++f) {
    const Vector3 n = face_normal(box, f);
    stl += "facet normal " + std::to_string(n.x()) + " " + std::to_string(n.y()) + " " +
           std::to_string(n.z()) + "\nouter loop\n";
    for (auto i : box.faces[f]) {
      const Vector3 v = box.vertices[i] + Vector3::Constant(0.5);
      stl += "vertex " + std::to_string(v.x()) + " " + std::to_string(v.y()) + " " +
             std::to_string(v.z()) + "\n";
    }
    stl += "endloop\nendfacet\n";
  }
  stl += "endsolid cube\n";
  const std::string stl_path = dir.file("b.stl", stl);

  for (const std::string& p : {off, obj, ply, stl_path}) {
    const TriangleMesh m = load_mesh(p);
    EXPECT_EQ(m.faces.size(), 12u) << p;
    EXPECT_EQ(m.vertices.size(), 8u) << p;  // identical vertices joined
    EXPECT_NEAR(surface_area(m), 6.0, 1e-6) << p;
    EXPECT_NEAR(signed_volume(m), 1.0, 1e-6) << p;
    EXPECT_TRUE(is_closed_and_oriented(m)) << p;
  }
}

TEST(LoadMesh, BrokenFilesNameFileAndProblem) {
  TempDir dir;
  expect_load_error(dir.path("missing.off"), "no such file");
  expect_load_error(dir.file("empty.off", ""), "empty");
  expect_load_error(dir.file("nan.obj", "v 0 0 0\nv 1 0 0\nv nan 1 0\nf 1 2 3\n"), "non-finite");
  expect_load_error(dir.file("inf.ply",
                             "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\n"
                             "property float y\nproperty float z\nelement face 1\n"
                             "property list uchar int vertex_indices\nend_header\n"
                             "0 0 0\n1 0 0\n0 inf 0\n3 0 1 2\n"),
                    "non-finite");
  expect_load_error(dir.file("flat.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n2 0 0\n3 0 1 2\n"),
                    "degenerate");
  expect_load_error(dir.file("garbage.off", "this is not a mesh at all\n\x01\x02\x03"),
                    "OFF header");
  // assimp refuses it; its own reason follows ours and its wording varies between versions.
  expect_load_error(dir.file("garbage.obj", "\x01\x02 nothing useful\n"), "cannot import");
  expect_load_error(dir.file("points.off", "OFF\n3 0 0\n0 0 0\n1 0 0\n0 1 0\n"), "empty");
  expect_load_error(dir.file("short.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n"), "ends early");
  expect_load_error(dir.file("nan.off", "OFF\n3 1 0\n0 0 0\n1 0 0\nnan 1 0\n3 0 1 2\n"),
                    "non-finite");
  // Out-of-range index: assimp or our own check must reject it, never read out of bounds.
  expect_load_error(dir.file("range.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 7\n"),
                    "uses vertex 7");
}

TEST(SaveMesh, RoundTripOffAndPly) {
  TempDir dir;
  const TriangleMesh bottle = make_bottle(16);
  for (const char* name : {"bottle.off", "bottle.ply"}) {
    const std::string p = dir.path(name);
    save_mesh(bottle, p);
    const TriangleMesh back = load_mesh(p);
    EXPECT_EQ(back.faces.size(), bottle.faces.size()) << name;
    EXPECT_NEAR(signed_volume(back), signed_volume(bottle), 1e-9) << name;
    EXPECT_NEAR(surface_area(back), surface_area(bottle), 1e-9) << name;
  }
  EXPECT_THROW(save_mesh(bottle, dir.path("bottle.xyz")), std::runtime_error);
  EXPECT_THROW(save_mesh(bottle, dir.path("no/such/dir/b.off")), std::runtime_error);
}

}  // namespace
}  // namespace vtloc::geometry
