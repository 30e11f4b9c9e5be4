// Point-cloud files: PLY ascii/binary with extra properties and elements, CSV contacts, errors.
#include "vtloc/geometry/point_cloud.h"

#include <gtest/gtest.h>

#include <cstring>
#include <functional>

#include "test_util.h"

namespace vtloc::geometry {
namespace {

using test::TempDir;

template <typename T>
void put(std::string& s, T v) {
  char b[sizeof(T)];
  std::memcpy(b, &v, sizeof(T));
  s.append(b, sizeof(T));
}

void expect_error(const std::function<void()>& f, const std::string& fragment) {
  try {
    f();
    ADD_FAILURE() << "no error, expected '" << fragment << "'";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
  }
}

TEST(PlyCloud, AsciiWithExtraPropertiesAndElements) {
  TempDir dir;
  const std::string p = dir.file("a.ply",
                                 "ply\r\nformat ascii 1.0\r\ncomment from a scanner\r\n"
                                 "element vertex 3\r\nproperty uchar red\r\nproperty float x\r\n"
                                 "property float y\r\nproperty double z\r\n"
                                 "property list uchar int idx\r\n"
                                 "element face 1\r\nproperty list uchar int vertex_indices\r\n"
                                 "end_header\r\n"
                                 "255 1.5 -2 3e-2 2 7 8\r\n0 0 0 0 0\r\n9 -1 -2 -3 1 4\r\n"
                                 "3 0 1 2\r\n");
  const PointCloud c = read_ply_cloud(p);
  ASSERT_EQ(c.size(), 3u);
  EXPECT_EQ(c.points[0], Vector3(1.5, -2, 0.03));
  EXPECT_EQ(c.points[1], Vector3(0, 0, 0));
  EXPECT_EQ(c.points[2], Vector3(-1, -2, -3));
}

TEST(PlyCloud, BinaryFloatWithPaddingProperties) {
  TempDir dir;
  std::string s =
      "ply\nformat binary_little_endian 1.0\nelement camera 1\nproperty int id\n"
      "element vertex 2\nproperty float x\nproperty short pad\nproperty float y\n"
      "property float z\nproperty list uchar float extra\nend_header\n";
  put<std::int32_t>(s, 42);
  put<float>(s, 0.25f), put<std::int16_t>(s, -7), put<float>(s, 0.5f), put<float>(s, -1.0f);
  put<std::uint8_t>(s, 2), put<float>(s, 9.f), put<float>(s, 9.f);
  put<float>(s, 3.f), put<std::int16_t>(s, 0), put<float>(s, 4.f), put<float>(s, 5.f);
  put<std::uint8_t>(s, 0);
  const PointCloud c = read_ply_cloud(dir.file("b.ply", s));
  ASSERT_EQ(c.size(), 2u);
  EXPECT_EQ(c.points[0], Vector3(0.25, 0.5, -1.0));
  EXPECT_EQ(c.points[1], Vector3(3, 4, 5));
}

TEST(PlyCloud, WriteReadRoundTripBothFormats) {
  TempDir dir;
  PointCloud c;
  for (int i = 0; i < 100; ++i) c.points.emplace_back(0.1 * i, std::sqrt(i + 0.3), -1.0 / (i + 1));
  for (PlyFormat f : {PlyFormat::ascii, PlyFormat::binary_little_endian}) {
    const std::string p = dir.path(f == PlyFormat::ascii ? "a.ply" : "b.ply");
    write_ply_cloud(c, p, f);
    const PointCloud back = read_ply_cloud(p);
    ASSERT_EQ(back.size(), c.size());
    for (std::size_t i = 0; i < c.size(); ++i) EXPECT_EQ(back.points[i], c.points[i]);
  }
}

TEST(PlyCloud, ErrorsNameFileAndProblem) {
  TempDir dir;
  const std::string head = "ply\nformat ascii 1.0\nelement vertex 2\n";
  const std::string xyz = "property float x\nproperty float y\nproperty float z\n";
  const std::string p1 = dir.file("nox.ply", head +
                                                 "property float y\nproperty float z\n"
                                                 "end_header\n1 2\n3 4\n");
  expect_error([&] { read_ply_cloud(p1); }, "lacks float/double x, y, z");
  expect_error([&] { read_ply_cloud(p1); }, p1);
  expect_error([&] { read_ply_cloud(dir.file("t.ply", head + xyz + "end_header\n1 2 3\n")); },
               "truncated");
  expect_error(
      [&] { read_ply_cloud(dir.file("n.ply", head + xyz + "end_header\n1 2 3\n1 a 3\n")); },
      "'a' is not a number");
  expect_error(
      [&] {
        read_ply_cloud(dir.file("be.ply",
                                "ply\nformat binary_big_endian 1.0\n"
                                "element vertex 0\n" +
                                    xyz + "end_header\n"));
      },
      "unsupported format");
  expect_error([&] { read_ply_cloud(dir.file("h.ply", "ply\nformat ascii 1.0\n")); }, "end_header");
  expect_error([&] { read_ply_cloud(dir.file("g.ply", "garbage")); }, "not a PLY");
  expect_error([&] { read_ply_cloud(dir.path("missing.ply")); }, "cannot open");
  std::string bin =
      "ply\nformat binary_little_endian 1.0\nelement vertex 1000\n" + xyz + "end_header\n";
  put<float>(bin, 1.f);
  expect_error([&] { read_ply_cloud(dir.file("tb.ply", bin)); }, "truncated");
}

TEST(ContactsCsv, HeaderCommentsSpacesAndErrors) {
  TempDir dir;
  const PointCloud c =
      read_contacts_csv(dir.file("c.csv", "x, y, z\n# a comment\n0.1, 0.2 ,0.3\n\n-1e-3,2,3\r\n"));
  ASSERT_EQ(c.size(), 2u);
  EXPECT_EQ(c.points[0], Vector3(0.1, 0.2, 0.3));
  EXPECT_EQ(c.points[1], Vector3(-1e-3, 2, 3));
  EXPECT_EQ(read_contacts_csv(dir.file("nh.csv", "1,2,3\n")).size(), 1u);
  expect_error([&] { read_contacts_csv(dir.file("b1.csv", "x,y,z\n1,2\n")); }, "line 2");
  expect_error([&] { read_contacts_csv(dir.file("b2.csv", "1,2\n")); }, "line 1");
  expect_error([&] { read_contacts_csv(dir.file("b3.csv", "1,2,3,4\n")); }, "3 values");
  expect_error([&] { read_contacts_csv(dir.file("b4.csv", "1,2,3\n1,nan,3\n")); }, "line 2");
  expect_error([&] { read_contacts_csv(dir.path("none.csv")); }, "cannot open");
  PointCloud w;
  w.points = {Vector3(1.0 / 3, 2, 3), Vector3(-4, 5e-9, 6)};
  write_contacts_csv(w, dir.path("w.csv"));
  const PointCloud r = read_contacts_csv(dir.path("w.csv"));
  ASSERT_EQ(r.size(), 2u);
  EXPECT_EQ(r.points[0], w.points[0]);
  EXPECT_EQ(r.points[1], w.points[1]);
}

TEST(PointCloud, Transformed) {
  PointCloud c;
  c.points = {Vector3(1, 0, 0)};
  const Pose p = Pose::from_euler_zyx(Vector3(0, 0, 1), M_PI / 2, 0, 0);
  EXPECT_LT((transformed(c, p).points[0] - Vector3(0, 1, 1)).norm(), 1e-15);
}

}  // namespace
}  // namespace vtloc::geometry
