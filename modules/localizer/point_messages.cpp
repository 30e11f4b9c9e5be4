#include "point_messages.h"

#include <cmath>
#include <stdexcept>

#include "vtloc/ports/errors.h"
#include "vtloc/ports/point_cloud.h"
#include "vtloc/ports/portable.h"

namespace vtloc::localizer {

namespace {

bool is_triple(const ports::Value& v) {
  const ports::Bottle* l = v.asList();
  return l != nullptr && l->size() == 3 && l->get(0).isNumber() && l->get(1).isNumber() &&
         l->get(2).isNumber();
}

void check_count(std::size_t n, std::size_t max_points) {
  if (n > max_points) {
    throw std::invalid_argument(std::to_string(n) + " points, more than the limit of " +
                                std::to_string(max_points));
  }
}

}  // namespace

Points points_from_bottle(const ports::Bottle& b, std::size_t max_points) {
  const ports::Bottle* items = &b;
  // One wrapping list, e.g. ((x y z) (x y z)) typed on a text connection.
  if (b.size() == 1 && b.get(0).isList() && !is_triple(b.get(0))) items = b.get(0).asList();
  Points out;
  if (items->empty()) return out;
  if (items->get(0).isList()) {
    check_count(items->size(), max_points);
    out.reserve(items->size());
    for (std::size_t i = 0; i < items->size(); ++i) {
      const ports::Value& v = items->get(i);
      if (!is_triple(v)) {
        throw std::invalid_argument("item " + std::to_string(i) +
                                    " is not a list of 3 numbers: " + v.toString().substr(0, 60));
      }
      const ports::Bottle& l = *v.asList();
      out.emplace_back(l.get(0).asFloat64(), l.get(1).asFloat64(), l.get(2).asFloat64());
    }
    return out;
  }
  if (items->size() % 3 != 0) {
    throw std::invalid_argument("a flat list needs 3k numbers, got " +
                                std::to_string(items->size()) + " items");
  }
  check_count(items->size() / 3, max_points);
  out.reserve(items->size() / 3);
  for (std::size_t i = 0; i < items->size(); i += 3) {
    for (std::size_t k = 0; k < 3; ++k) {
      if (!items->get(i + k).isNumber()) {
        throw std::invalid_argument("item " + std::to_string(i + k) + " is not a number: " +
                                    items->get(i + k).toString().substr(0, 60));
      }
    }
    out.emplace_back(items->get(i).asFloat64(), items->get(i + 1).asFloat64(),
                     items->get(i + 2).asFloat64());
  }
  return out;
}

void write_wire(const CloudMessage& m, std::string& out, ports::Dialect d) {
  ports::PointCloudXYZ c;
  c.width = static_cast<std::int32_t>(m.points.size());
  c.height = 1;
  c.points.reserve(m.points.size());
  for (const auto& p : m.points) {
    c.points.push_back(
        {static_cast<float>(p.x()), static_cast<float>(p.y()), static_cast<float>(p.z())});
  }
  ports::write_wire(c, out, d);
}

void read_wire(CloudMessage& m, std::string_view bytes, ports::Dialect d,
               const ports::BottleLimits& limits) {
  m.points.clear();
  // A point cloud's header must match the byte count exactly, so a Bottle is never mistaken
  // for one; anything that fails as a cloud is tried as a Bottle.
  std::string cloud_error;
  try {
    ports::PointCloudXYZ c;
    ports::read_wire(c, bytes, d, limits);
    check_count(c.points.size(), CloudMessage::kMaxPoints);
    m.points.reserve(c.points.size());
    for (const auto& p : c.points) m.points.emplace_back(p.x, p.y, p.z);
    m.from_point_cloud = true;
    return;
  } catch (const ports::ParseError& e) {
    cloud_error = e.what();
  }
  ports::BottleLimits bottle_limits = limits;
  bottle_limits.max_depth = std::min<std::size_t>(limits.max_depth, 4);
  ports::Bottle b;
  try {
    ports::read_wire(b, bytes, d, bottle_limits);
  } catch (const ports::ParseError& e) {
    throw ports::ParseError(
        std::string("neither a point cloud (") + cloud_error + ") nor a Bottle: " + e.what(),
        e.offset());
  }
  m.points = points_from_bottle(b, CloudMessage::kMaxPoints);
  m.from_point_cloud = false;
}

HandVelocity velocity_from_numbers(const std::vector<double>& v) {
  if (v.size() != 3 && v.size() != 6 && v.size() != 9) {
    throw std::invalid_argument("velocity needs 3, 6 or 9 numbers (linear, angular, pivot), got " +
                                std::to_string(v.size()));
  }
  for (double x : v)
    if (!std::isfinite(x)) throw std::invalid_argument("velocity has a non-finite component");
  HandVelocity h;
  h.linear = {v[0], v[1], v[2]};
  if (v.size() >= 6) h.angular = {v[3], v[4], v[5]};
  if (v.size() == 9) {
    h.has_pivot = true;
    h.pivot = {v[6], v[7], v[8]};
  }
  return h;
}

std::size_t drop_invalid(Points& points, double max_norm) {
  const std::size_t before = points.size();
  std::erase_if(points, [&](const geometry::Vector3& p) {
    return !p.allFinite() || p.squaredNorm() > max_norm * max_norm;
  });
  return before - points.size();
}

std::string ScreenedPoints::dropped_note() const {
  return std::to_string(dropped) + " of " + std::to_string(received) +
         " points non-finite or too far";
}

ScreenedPoints screen_cloud(Points points, std::size_t max_points, double max_norm) {
  ScreenedPoints s;
  s.received = points.size();
  if (s.received > max_points) {
    s.refused = std::to_string(s.received) + " points, more than max_cloud_points " +
                std::to_string(max_points);
    return s;
  }
  s.dropped = drop_invalid(points, max_norm);
  s.points = std::move(points);
  return s;
}

ScreenedPoints screen_contacts(const ports::Bottle& b, std::size_t max_points, double max_norm) {
  ScreenedPoints s;
  try {
    s.points = points_from_bottle(b, max_points);
  } catch (const std::exception& e) {
    s.refused = e.what();
    return s;
  }
  s.received = s.points.size();
  s.dropped = drop_invalid(s.points, max_norm);
  return s;
}

}  // namespace vtloc::localizer
