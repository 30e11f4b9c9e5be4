#pragma once
// The free-space (visibility) term's geometry (see FreeSpace in proximity_model.h): how deep a
// probe violates it, and the term for a given mesh.
#include <memory>

#include "vtloc/geometry/exact_backend.h"
#include "vtloc/geometry/grid_backend.h"
#include "vtloc/mupf/proximity_model.h"

namespace vtloc::mupf {

/// Depth (>= 0, 0 when free) of one probe, with the probe and the camera in the object frame.
double free_space_depth(const FreeSpace& free_space, const geometry::Vector3& probe,
                        const geometry::Vector3& camera);

/// The term for a mesh seen from `viewpoint` (root frame): by signed distance where the mesh has
/// an inside (the grid's when given and signed, else the exact backend's), else by rays from the
/// probes to the camera (open meshes).
FreeSpace make_free_space(std::shared_ptr<const geometry::ExactBackend> exact,
                          std::shared_ptr<const geometry::GridBackend> grid,
                          const geometry::Vector3& viewpoint);

}  // namespace vtloc::mupf
