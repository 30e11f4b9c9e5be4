#pragma once
// yarp::sig::PointCloud<DataXYZ> on the wire. Not a Bottle: a packed 13-byte header
// (int32 width, int32 height, int32 pointType, int8 isDense), then int32 LIST|FLOAT64 (sic),
// int32 width*height, and 16 bytes per point (float x, y, z, pad).
//
// The reader also takes every other point type a YARP writer sends that has x y z first
// (XYZ_RGBA from RGB-D cameras, XYZ_I, INTEREST_POINT_XYZ, XYZ_NORMAL, XYZ_NORMAL_RGBA) and
// keeps x y z, as PointCloud<DataXYZ>::read converts field by field. Each point is read with
// the stride the writer used (sizeof the sender's struct: 32 or 48 bytes), which for XYZ_I and
// INTEREST_POINT_XYZ is not the 20 bytes YARP 3.12's own converting reader steps by.
// An empty cloud is not sent (YARP's readers refuse a zero-length vector): see empty_on_wire.

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "vtloc/ports/bottle.h"

namespace vtloc::ports {

struct PointXYZ {
  float x = 0, y = 0, z = 0;
  friend bool operator==(const PointXYZ&, const PointXYZ&) = default;
};

struct PointCloudXYZ {
  static constexpr std::int32_t kPointType = 2;  // PCL_POINT_XYZ
  std::int32_t width = 0;                        // for unorganised clouds: the number of points
  std::int32_t height = 1;
  bool dense = true;
  std::vector<PointXYZ> points;  // width*height
  friend bool operator==(const PointCloudXYZ&, const PointCloudXYZ&) = default;
};

void write_wire(const PointCloudXYZ& c, std::string& out, Dialect d);
inline bool empty_on_wire(const PointCloudXYZ& c) { return c.points.empty(); }
// Throws ParseError on a wrong point type, size mismatch or truncated data.
void read_wire(PointCloudXYZ& c, std::string_view bytes, Dialect d, const BottleLimits& limits);

}  // namespace vtloc::ports
