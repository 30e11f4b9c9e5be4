// libFuzzer target: what the localizer's input ports decode, exactly as the module does it —
// cloud:i (CloudMessage: a PointCloud<DataXYZ> or a Bottle of points, then screen_cloud),
// contacts:i (a Bottle, then screen_contacts) and velocity:i (a yarp::sig::Vector, then
// velocity_from_numbers). Byte 0 picks the port and the dialect. Every input must either decode
// or throw ports::ParseError / std::invalid_argument (what the module logs and ignores); what
// decodes must hold only finite points within the bound.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <stdexcept>
#include <string_view>

#include "point_messages.h"
#include "vtloc/ports/errors.h"
#include "vtloc/ports/portable.h"
#include "vtloc/ports/sig_types.h"

namespace vl = vtloc::localizer;
namespace vp = vtloc::ports;

namespace {

// The module's defaults (localizer_settings.h), smaller limits for the port's decoder.
constexpr std::size_t kMaxCloudPoints = 200000;
constexpr std::size_t kMaxContacts = 64;
constexpr double kMaxCoordinate = 10.0;

vp::BottleLimits limits() {
  vp::BottleLimits l;
  l.max_bytes = 1 << 20;
  l.max_items = 1 << 16;
  return l;
}

void check(bool ok) {
  if (!ok) std::abort();
}

void check_screened(const vl::ScreenedPoints& s, std::size_t max_points) {
  if (!s.refused.empty()) return;
  check(s.points.size() + s.dropped == s.received);
  check(s.received <= max_points);
  for (const auto& p : s.points) check(p.allFinite() && p.norm() <= kMaxCoordinate);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size < 1) return 0;
  const std::string_view in(reinterpret_cast<const char*>(data) + 1, size - 1);
  const vp::Dialect d = (data[0] & 1) != 0 ? vp::Dialect::yarp4 : vp::Dialect::yarp3;
  try {
    switch ((data[0] >> 1) % 3) {
      case 0: {
        vl::CloudMessage m;
        vl::read_wire(m, in, d, limits());
        check_screened(vl::screen_cloud(m.points, kMaxCloudPoints, kMaxCoordinate),
                       kMaxCloudPoints);
        break;
      }
      case 1: {
        vp::Bottle b;
        vp::read_wire(b, in, d, limits());
        check_screened(vl::screen_contacts(b, kMaxContacts, kMaxCoordinate), kMaxContacts);
        break;
      }
      default: {
        vp::Vector v;
        vp::read_wire(v, in, d, limits());
        const vl::HandVelocity h = vl::velocity_from_numbers(v.values);
        check(h.linear.allFinite() && h.angular.allFinite() && h.pivot.allFinite());
        break;
      }
    }
  } catch (const vp::ParseError&) {
  } catch (const std::invalid_argument&) {
  }
  return 0;
}
