#pragma once
// Named objects of the thesis and a resolver for command-line object specs.
#include <optional>
#include <string>
#include <vector>

#include "vtloc/geometry/triangle_mesh.h"

namespace vtloc::geometry {

/// Preset names: "thesis_box" (alias "box") 0.24 x 0.17 x 0.055 m, "rice_box" 0.205 x 0.13 x
/// 0.055 m, "book" 0.23 x 0.178 x 0.04 m, "bottle" ~0.084 x 0.095 x 0.187 m. All centred.
std::vector<std::string> preset_names();
bool is_preset(const std::string& name);
/// Throws std::invalid_argument listing the valid names when `name` is unknown.
TriangleMesh make_preset(const std::string& name);

/// True for the box-shaped presets (their rotational symmetry group is the 4 rotations
/// identity and 180 degrees about x, y and z).
bool is_box_preset(const std::string& name);

/// A preset name or a mesh file path. Files are recentred at their bounding-box centre (objects
/// live centred in their frame). With `largest_dimension`, the result is uniformly rescaled so
/// that its largest bounding-box side has that length (m). Throws with a clear message.
TriangleMesh resolve_object(const std::string& spec,
                            std::optional<double> largest_dimension = std::nullopt);

}  // namespace vtloc::geometry
