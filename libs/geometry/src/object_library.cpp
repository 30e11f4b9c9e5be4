// Thesis objects by name, or mesh files, resolved into centred meshes.
#include "vtloc/geometry/object_library.h"

#include <filesystem>
#include <stdexcept>

#include "vtloc/geometry/mesh_io.h"
#include "vtloc/geometry/mesh_ops.h"
#include "vtloc/geometry/primitives.h"

namespace vtloc::geometry {

std::vector<std::string> preset_names() {
  return {"thesis_box", "box", "rice_box", "book", "bottle"};
}

bool is_preset(const std::string& name) {
  for (const auto& n : preset_names()) {
    if (n == name) return true;
  }
  return false;
}

bool is_box_preset(const std::string& name) { return is_preset(name) && name != "bottle"; }

TriangleMesh make_preset(const std::string& name) {
  if (name == "thesis_box" || name == "box") return make_box(0.24, 0.17, 0.055);
  if (name == "rice_box") return make_box(0.205, 0.13, 0.055);
  if (name == "book") return make_box(0.23, 0.178, 0.04);
  if (name == "bottle") return make_bottle();
  std::string valid;
  for (const auto& n : preset_names()) valid += (valid.empty() ? "" : ", ") + n;
  throw std::invalid_argument("unknown object preset '" + name + "' (valid: " + valid + ")");
}

TriangleMesh resolve_object(const std::string& spec, std::optional<double> largest_dimension) {
  if (spec.empty()) throw std::invalid_argument("empty object spec (preset name or mesh file)");
  if (is_preset(spec)) {
    TriangleMesh m = make_preset(spec);
    if (largest_dimension) rescale_to_largest_dimension(m, *largest_dimension);
    return m;
  }
  std::error_code ec;
  if (!std::filesystem::exists(spec, ec)) {
    std::string valid;
    for (const auto& n : preset_names()) valid += (valid.empty() ? "" : ", ") + n;
    throw std::invalid_argument("object '" + spec + "' is neither a preset (" + valid +
                                ") nor an existing mesh file");
  }
  MeshLoadOptions opt;
  opt.largest_dimension = largest_dimension;
  opt.recenter = true;
  return load_mesh(spec, opt);
}

}  // namespace vtloc::geometry
