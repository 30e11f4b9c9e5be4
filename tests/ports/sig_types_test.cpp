// Vector, Matrix, Stamp and PointCloud wire forms against the reference vectors (§2.5, §4.3).
#include "vtloc/ports/sig_types.h"

#include <gtest/gtest.h>

#include "hex.h"
#include "vtloc/ports/errors.h"
#include "vtloc/ports/point_cloud.h"
#include "vtloc/ports/portable.h"

using namespace vtloc::ports;
using vtloc::ports::test::hex;
using vtloc::ports::test::to_hex;

template <typename T>
std::string wire(const T& v, Dialect d) {
  std::string out;
  write_wire(v, out, d);
  return out;
}

static_assert(Portable<Bottle> && Portable<Vector> && Portable<Matrix> && Portable<Stamp> &&
              Portable<PointCloudXYZ>);

TEST(SigTypes, VectorGolden) {
  Vector v{{1.0, 2.5, -1.0}};
  std::string body = "00 00 00 00 00 00 F0 3F  00 00 00 00 00 00 04 40  00 00 00 00 00 00 F0 BF";
  EXPECT_EQ(to_hex(wire(v, Dialect::yarp4)), to_hex(hex("14 01 00 00 03 00 00 00" + body)));
  EXPECT_EQ(to_hex(wire(v, Dialect::yarp3)), to_hex(hex("0A 01 00 00 03 00 00 00" + body)));
  Vector back;
  read_wire(back, hex("14 01 00 00 03 00 00 00" + body), Dialect::yarp4, {});
  EXPECT_EQ(back, v);
  // It is a Bottle: a stock reader prints it as three floats.
  EXPECT_EQ(Bottle::fromBinary(wire(v, Dialect::yarp3), Dialect::yarp3).toString(), "1.0 2.5 -1.0");
  // Numbers typed as text also read as a Vector.
  read_wire(back, Bottle::fromString("1 2.5 -1").toBinary(), default_dialect(), {});
  EXPECT_EQ(back, v);
}

TEST(SigTypes, MatrixGolden) {
  Matrix m{2, 3, {1, 2, 3, 4, 5, 6}};
  std::string bytes = wire(m, Dialect::yarp4);
  EXPECT_EQ(to_hex(bytes.substr(0, 32)),
            to_hex(hex("00 01 00 00 03 00 00 00 01 00 00 00 02 00 00 00 01 00 00 00 03 00 00 00 "
                       "14 01 00 00 06 00 00 00")));
  EXPECT_EQ(bytes.size(), 32u + 6 * 8);
  Matrix back;
  read_wire(back, bytes, Dialect::yarp4, {});
  EXPECT_EQ(back, m);
  EXPECT_EQ(back(1, 0), 4.0);
  // rows*cols that would overflow 64 bits is an error, not undefined behaviour.
  Bottle huge = Bottle::fromString("4611686018427387904 4 (1.0)");
  EXPECT_THROW(read_wire(back, huge.toBinary(), Dialect::yarp4, {}), ParseError);
}

TEST(SigTypes, StampGoldenAndText) {
  Stamp s{7, 12.5};
  EXPECT_EQ(to_hex(wire(s, Dialect::yarp4)),
            to_hex(hex("00 01 00 00 02 00 00 00 01 00 00 00 07 00 00 00 14 00 00 00 "
                       "00 00 00 00 00 00 29 40")));
  EXPECT_EQ(to_hex(wire(s, Dialect::yarp3)),
            to_hex(hex("00 01 00 00 02 00 00 00 01 00 00 00 07 00 00 00 0A 00 00 00 "
                       "00 00 00 00 00 00 29 40")));
  EXPECT_EQ(s.toText(), "7 12.5");
  EXPECT_EQ(Stamp::fromText("7 12.5"), s);
  EXPECT_THROW(Stamp::fromText("x"), ParseError);
}

TEST(SigTypes, PointCloudGolden) {
  PointCloudXYZ c;
  c.width = 2;
  c.height = 1;
  c.points = {{1, 2, 3}, {4, 5, 6}};
  const std::string v4 =
      "02 00 00 00 01 00 00 00 02 00 00 00 01  14 01 00 00 02 00 00 00 "
      "00 00 80 3F 00 00 00 40 00 00 40 40 00 00 00 00  00 00 80 40 00 00 A0 40 00 00 C0 40 00 00 "
      "00 00";
  EXPECT_EQ(to_hex(wire(c, Dialect::yarp4)), to_hex(hex(v4)));
  std::string v3 = hex(v4);
  v3[13] = 0x0A;
  EXPECT_EQ(to_hex(wire(c, Dialect::yarp3)), to_hex(v3));
  PointCloudXYZ back;
  read_wire(back, hex(v4), Dialect::yarp4, {});
  EXPECT_EQ(back, c);
}

TEST(SigTypes, PointCloudLargeRoundTripAndErrors) {
  PointCloudXYZ c;
  c.width = 6250;  // 100 kB of points
  for (int i = 0; i < c.width; ++i) c.points.push_back({i * 0.5f, -i * 0.25f, 1.0f / (i + 1)});
  std::string bytes = wire(c, Dialect::yarp3);
  EXPECT_EQ(bytes.size(), 21u + 6250 * 16);
  PointCloudXYZ back;
  read_wire(back, bytes, Dialect::yarp3, {});
  EXPECT_EQ(back, c);
  EXPECT_THROW(read_wire(back, bytes.substr(0, bytes.size() - 1), Dialect::yarp3, {}), ParseError);
  std::string wrong_type = bytes;
  wrong_type[8] = 6;
  EXPECT_THROW(read_wire(back, wrong_type, Dialect::yarp3, {}), ParseError);
  std::string wrong_count = bytes;
  wrong_count[0] = 1;  // width 6250 -> something else
  EXPECT_THROW(read_wire(back, wrong_count, Dialect::yarp3, {}), ParseError);
}

// Clouds of the other YARP point types, laid out by hand from yarp/sig/PointCloudTypes.h (packed
// structs; a YARP writer sends sizeof(T) bytes per point after the same header): the reader
// keeps x y z of each point. (A real YARP 3.12.3 PointCloud<DataXYZRGBA> of 3 points was 117
// bytes, 21 + 3 x 32, and read as its points; so was a DataXYZI cloud at 32 bytes a point.)
namespace {
std::string float_bytes(std::initializer_list<float> fs) {
  std::string s;
  for (float f : fs) s.append(reinterpret_cast<const char*>(&f), 4);  // little-endian host
  return s;
}
std::string cloud_header(std::int32_t width, std::int32_t type, std::int32_t count) {
  std::string s;
  for (std::int32_t v : {width, std::int32_t{1}, type})
    s.append(reinterpret_cast<const char*>(&v), 4);
  s.push_back(1);
  const std::int32_t tag = 0x100 | 20;
  s.append(reinterpret_cast<const char*>(&tag), 4);
  s.append(reinterpret_cast<const char*>(&count), 4);
  return s;
}
}  // namespace

TEST(SigTypes, PointCloudReaderTakesXyzOfXyzRgba) {
  // PCL_POINT_XYZ_RGBA = XYZ | RGBA | PADDING3: x y z pad, then b g r a and 12 bytes of padding.
  const std::int32_t type = (1 << 1) | (1 << 2) | (1 << 25);
  EXPECT_EQ(type, 33554438);
  std::string b = cloud_header(2, type, 2);
  b += float_bytes({1.5f, -2.0f, 0.25f, 0.0f}) + std::string("\x10\x20\x30\xFF", 4) +
       std::string(12, '\0');
  b += float_bytes({4.0f, 5.0f, 6.0f, 0.0f}) + std::string("\x01\x02\x03\x04", 4) +
       std::string(12, '\0');
  ASSERT_EQ(b.size(), 21u + 2 * 32);
  PointCloudXYZ c;
  read_wire(c, b, Dialect::yarp4, {});
  EXPECT_EQ(c.points, (std::vector<PointXYZ>{{1.5f, -2.0f, 0.25f}, {4.0f, 5.0f, 6.0f}}));
  EXPECT_EQ(c.width, 2);
  // The stride is the XYZ_RGBA one: 16-byte points would not fill the data.
  EXPECT_THROW(read_wire(c, b.substr(0, 21 + 32), Dialect::yarp4, {}), ParseError);
}

TEST(SigTypes, PointCloudReaderTakesXyzOfEveryTypeWithXyzFirst) {
  struct Case {
    std::int32_t type;
    std::size_t stride;
  };
  const Case cases[] = {
      {(1 << 1) | (1 << 3), 32},                         // XYZ_I: x y z pad, i pad pad pad
      {(1 << 1) | (1 << 4), 32},                         // INTEREST_POINT_XYZ
      {(1 << 1) | (1 << 5) | (1 << 6) | (1 << 25), 48},  // XYZ_NORMAL
      {(1 << 1) | (1 << 2) | (1 << 5) | (1 << 6) | (1 << 24), 48},  // XYZ_NORMAL_RGBA
  };
  for (const Case& k : cases) {
    std::string b = cloud_header(3, k.type, 3);
    for (int i = 0; i < 3; ++i) {
      std::string point = float_bytes({float(i), float(10 * i), -0.5f});
      point.resize(k.stride, '\x7F');  // the other fields: anything
      b += point;
    }
    PointCloudXYZ c;
    read_wire(c, b, Dialect::yarp3, {});
    EXPECT_EQ(c.points, (std::vector<PointXYZ>{{0, 0, -0.5f}, {1, 10, -0.5f}, {2, 20, -0.5f}}))
        << "type " << k.type;
  }
}

TEST(SigTypes, PointCloudReaderRefusesTypesWithoutXyz) {
  for (std::int32_t type : {1 /* XY */, (1 << 5) | (1 << 6) | (1 << 25) /* NORMAL */, 6, 0}) {
    std::string b = cloud_header(1, type, 1) + std::string(16, '\0');
    PointCloudXYZ c;
    try {
      read_wire(c, b, Dialect::yarp4, {});
      ADD_FAILURE() << "type " << type << " accepted";
    } catch (const ParseError& e) {
      EXPECT_NE(std::string(e.what()).find("has no x y z"), std::string::npos) << e.what();
    }
  }
}
