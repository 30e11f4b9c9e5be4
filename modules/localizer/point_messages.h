#pragma once
// What the localizer's input ports accept, decoded into root-frame points. Decoding never
// trusts a peer: sizes are checked against the bytes actually received (the port already
// refused oversize messages before allocating), and every problem is a std::invalid_argument
// (or ports::ParseError) with a one-line reason, which the module logs before ignoring the
// message.
#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

#include "vtloc/geometry/pose.h"
#include "vtloc/ports/bottle.h"

namespace vtloc::localizer {

using Points = std::vector<geometry::Vector3>;

/// Points from a Bottle: a list of (x y z) lists, a flat list of 3k numbers, or either wrapped
/// in one outer list. Throws std::invalid_argument naming the offending item, or when there
/// are more than `max_points` points.
Points points_from_bottle(const ports::Bottle& b, std::size_t max_points);

/// What arrives on cloud:i: a yarp::sig::PointCloud<DataXYZ> or a Bottle of points (the
/// wire form tells them apart: a point cloud must match its header exactly).
struct CloudMessage {
  Points points;
  bool from_point_cloud = false;
  /// Hard bound on decoded points (the configured maximum is checked again by the module).
  static constexpr std::size_t kMaxPoints = 4000000;
};
/// Writes the yarp::sig::PointCloud<DataXYZ> form (float coordinates).
void write_wire(const CloudMessage& m, std::string& out, ports::Dialect d);
/// An empty cloud is not sent (YARP's PointCloud readers refuse it; see ports/portable.h).
inline bool empty_on_wire(const CloudMessage& m) { return m.points.empty(); }
/// Throws ports::ParseError / std::invalid_argument on anything else.
void read_wire(CloudMessage& m, std::string_view bytes, ports::Dialect d,
               const ports::BottleLimits& limits);

/// Hand velocity from velocity:i: 3 numbers (linear, m/s), 6 (plus angular, rad/s) or 9
/// (plus the pivot of the rotation, root frame). Throws std::invalid_argument otherwise.
struct HandVelocity {
  geometry::Vector3 linear = geometry::Vector3::Zero();
  geometry::Vector3 angular = geometry::Vector3::Zero();
  bool has_pivot = false;
  geometry::Vector3 pivot = geometry::Vector3::Zero();
};
HandVelocity velocity_from_numbers(const std::vector<double>& v);

/// Drops non-finite points and points farther than `max_norm` from the origin; returns how many
/// were dropped.
std::size_t drop_invalid(Points& points, double max_norm);

/// A received cloud or contact set after the checks every consumer makes (the localizer and the
/// viewer): `refused` names why the whole message must be ignored (empty when it may be used);
/// otherwise `points` holds its finite points within the bound and `dropped` counts the others.
/// What to do with a partly dropped or empty set is the consumer's policy.
struct ScreenedPoints {
  Points points;
  std::size_t received = 0;
  std::size_t dropped = 0;
  std::string refused;
  /// "D of R points non-finite or too far" (for a log line).
  std::string dropped_note() const;
};
/// Refuses a cloud of more than `max_points` points.
ScreenedPoints screen_cloud(Points points, std::size_t max_points, double max_norm);
/// Decodes contact points with points_from_bottle (refused with its reason when it throws).
ScreenedPoints screen_contacts(const ports::Bottle& b, std::size_t max_points, double max_norm);

}  // namespace vtloc::localizer
