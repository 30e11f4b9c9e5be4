#pragma once
// A plain indexed triangle mesh (value type). Loading, validation and presets live elsewhere.
#include <array>
#include <cstdint>
#include <vector>

#include "vtloc/geometry/pose.h"

namespace vtloc::geometry {

struct TriangleMesh {
  std::vector<Vector3> vertices;
  std::vector<std::array<std::uint32_t, 3>> faces;  // counter-clockwise seen from outside

  std::size_t face_count() const { return faces.size(); }
};

}  // namespace vtloc::geometry
