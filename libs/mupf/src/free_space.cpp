// Free-space probes: signed distance for closed meshes, rays to the camera for any mesh.
#include "vtloc/mupf/free_space.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace vtloc::mupf {

double free_space_depth(const FreeSpace& free_space, const geometry::Vector3& probe,
                        const geometry::Vector3& camera) {
  if (free_space.signed_distance) {
    const double s = free_space.signed_distance(probe);
    return s < 0.0 ? -s : 0.0;
  }
  const geometry::Vector3 ray = camera - probe;
  const double length = ray.norm();
  if (!(length > 0.0)) return 0.0;
  const auto hit = free_space.rays->first_hit(probe, ray);
  if (!hit || !(hit->distance < length)) return 0.0;
  return std::min(hit->distance, free_space.distance(probe));
}

FreeSpace make_free_space(std::shared_ptr<const geometry::ExactBackend> exact,
                          std::shared_ptr<const geometry::GridBackend> grid,
                          const geometry::Vector3& viewpoint) {
  if (!exact) throw std::invalid_argument("free space: no exact backend");
  FreeSpace out;
  out.viewpoint = viewpoint;
  if (grid && grid->is_signed()) {
    out.signed_distance = [grid](const geometry::Vector3& q) { return grid->signed_distance(q); };
  } else if (exact->is_closed()) {
    out.signed_distance = [exact](const geometry::Vector3& q) { return exact->signed_distance(q); };
  } else {
    out.rays = std::make_shared<const geometry::RayCaster>(*exact);
    std::shared_ptr<const geometry::NearestPointBackend> nearest = grid;
    if (!nearest) nearest = exact;
    out.distance = [nearest](const geometry::Vector3& q) {
      return std::sqrt(nearest->squared_distance(q));
    };
  }
  return out;
}

}  // namespace vtloc::mupf
