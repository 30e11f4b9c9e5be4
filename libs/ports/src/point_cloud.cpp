#include "vtloc/ports/point_cloud.h"

#include <cstring>

#include "vtloc/ports/byte_order.h"
#include "vtloc/ports/errors.h"

namespace vtloc::ports {

namespace {
constexpr std::size_t kHeader = 13 + 8;  // packed header + vector tag and count
constexpr std::size_t kPointBytes = 16;

// The point types of yarp/sig/PointCloudTypes.h that YARP instantiates and that start with
// x y z, with sizeof of YARP's packed struct (the stride its writer uses).
struct SenderType {
  std::int32_t code;
  const char* name;
  std::size_t stride;
};
constexpr std::int32_t kXyz = 1 << 1, kRgba = 1 << 2, kIntensity = 1 << 3, kInterest = 1 << 4,
                       kNormal = 1 << 5, kCurvature = 1 << 6, kPadding2 = 1 << 24,
                       kPadding3 = 1 << 25;
constexpr SenderType kSenderTypes[] = {
    {kXyz, "XYZ", 16},
    {kXyz | kRgba | kPadding3, "XYZ_RGBA", 32},
    {kXyz | kIntensity, "XYZ_I", 32},
    {kXyz | kInterest, "INTEREST_POINT_XYZ", 32},
    {kXyz | kNormal | kCurvature | kPadding3, "XYZ_NORMAL", 48},
    {kXyz | kRgba | kNormal | kCurvature | kPadding2, "XYZ_NORMAL_RGBA", 48},
};

const SenderType* sender_type(std::int32_t code) {
  for (const SenderType& t : kSenderTypes)
    if (t.code == code) return &t;
  return nullptr;
}

}  // namespace

void write_wire(const PointCloudXYZ& c, std::string& out, Dialect d) {
  if (c.width < 0 || c.height < 0 ||
      c.points.size() != static_cast<std::size_t>(c.width) * static_cast<std::size_t>(c.height))
    throw std::invalid_argument("point cloud: points.size() != width*height");
  std::size_t start = out.size();
  out.reserve(start + kHeader + c.points.size() * kPointBytes);
  put_i32(out, c.width);
  put_i32(out, c.height);
  put_i32(out, PointCloudXYZ::kPointType);
  put_le(out, static_cast<std::int8_t>(c.dense ? 1 : 0));
  put_i32(out, tag::list | tag::float64(d));  // YARP writes the double tag even for floats
  put_i32(out, static_cast<std::int32_t>(c.points.size()));
  out.resize(start + kHeader + c.points.size() * kPointBytes);
  char* p = out.data() + start + kHeader;
  for (const PointXYZ& q : c.points) {
    const float f[4] = {q.x, q.y, q.z, 0.0f};
    if constexpr (std::endian::native == std::endian::little) {
      std::memcpy(p, f, kPointBytes);
    } else {
      std::string tmp;
      for (float v : f) put_le(tmp, v);
      std::memcpy(p, tmp.data(), kPointBytes);
    }
    p += kPointBytes;
  }
}

void read_wire(PointCloudXYZ& c, std::string_view bytes, Dialect, const BottleLimits& limits) {
  if (bytes.size() > limits.max_bytes) throw ParseError("point cloud: larger than the limit", 0);
  if (bytes.size() < kHeader) throw ParseError("point cloud: truncated header", bytes.size());
  const char* p = bytes.data();
  std::int32_t w = get_i32(p), h = get_i32(p + 4), type = get_i32(p + 8);
  const SenderType* sender = sender_type(type);
  if (sender == nullptr)
    throw ParseError("point cloud: point type " + std::to_string(type) +
                         " has no x y z to read (XYZ 2, XYZ_RGBA 33554438, XYZ_I 10, "
                         "INTEREST_POINT_XYZ 18, XYZ_NORMAL 33554530, XYZ_NORMAL_RGBA 16777318)",
                     8);
  std::int32_t t = get_i32(p + 13);
  if (t != (tag::list | tag::float64_v3) && t != (tag::list | tag::float64_v4))
    throw ParseError("point cloud: unexpected vector tag " + std::to_string(t), 13);
  std::int32_t n = get_i32(p + 17);
  if (w < 0 || h < 0 || n < 0 || static_cast<std::int64_t>(w) * h != n)
    throw ParseError("point cloud: " + std::to_string(n) + " points for " + std::to_string(w) +
                         "x" + std::to_string(h),
                     17);
  if (bytes.size() - kHeader != static_cast<std::size_t>(n) * sender->stride)
    throw ParseError("point cloud: " + std::to_string(bytes.size() - kHeader) + " data bytes for " +
                         std::to_string(n) + " " + sender->name + " points of " +
                         std::to_string(sender->stride) + " bytes",
                     kHeader);
  c.width = w;
  c.height = h;
  c.dense = p[12] != 0;
  c.points.resize(static_cast<std::size_t>(n));
  const char* q = p + kHeader;
  for (PointXYZ& pt : c.points) {
    pt.x = get_le<float>(q);
    pt.y = get_le<float>(q + 4);
    pt.z = get_le<float>(q + 8);
    q += sender->stride;
  }
}

}  // namespace vtloc::ports
