#pragma once
// Nearest-point queries on a triangle mesh surface, in the mesh (object) frame.
// Implementations must be safe to query concurrently from many threads once constructed.
#include <span>
#include <string>

#include "vtloc/geometry/pose.h"

namespace vtloc::geometry {

struct ClosestPoint {
  Vector3 point = Vector3::Zero();  // closest surface point (object frame)
  double squared_distance = 0.0;    // |query - point|^2
};

class NearestPointBackend {
 public:
  virtual ~NearestPointBackend() = default;
  virtual ClosestPoint closest(const Vector3& query) const = 0;
  virtual double squared_distance(const Vector3& query) const {
    return closest(query).squared_distance;
  }
  /// Batched form (out.size() == queries.size()); backends may override for speed.
  virtual void closest_batch(std::span<const Vector3> queries, std::span<ClosestPoint> out) const {
    for (std::size_t i = 0; i < queries.size(); ++i) out[i] = closest(queries[i]);
  }
  virtual std::string name() const = 0;
};

}  // namespace vtloc::geometry
