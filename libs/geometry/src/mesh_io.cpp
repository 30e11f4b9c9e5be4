// The only translation unit that includes assimp.
#include "vtloc/geometry/mesh_io.h"

#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <algorithm>
#include <assimp/Importer.hpp>
#include <cctype>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <stdexcept>
#include <unordered_map>

#include "off_format.h"
#include "vtloc/geometry/mesh_ops.h"

namespace vtloc::geometry {
namespace {

std::string lower_extension(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return ext;
}

[[noreturn]] void fail(const std::string& path, const std::string& problem) {
  throw std::runtime_error("mesh '" + path + "': " + problem);
}

// Merges every mesh of the scene (vertices already pre-transformed by assimp).
TriangleMesh from_scene(const aiScene& scene, const std::string& path) {
  TriangleMesh mesh;
  for (unsigned m = 0; m < scene.mNumMeshes; ++m) {
    const aiMesh& am = *scene.mMeshes[m];
    const auto offset = static_cast<std::uint32_t>(mesh.vertices.size());
    for (unsigned v = 0; v < am.mNumVertices; ++v) {
      const aiVector3D& p = am.mVertices[v];
      mesh.vertices.emplace_back(p.x, p.y, p.z);
    }
    for (unsigned f = 0; f < am.mNumFaces; ++f) {
      const aiFace& face = am.mFaces[f];
      if (face.mNumIndices != 3) {
        fail(path, "face " + std::to_string(f) + " of mesh " + std::to_string(m) + " has " +
                       std::to_string(face.mNumIndices) +
                       " vertices (points and lines are not surfaces)");
      }
      std::array<std::uint32_t, 3> t{};
      for (int k = 0; k < 3; ++k) {
        const unsigned idx = face.mIndices[k];
        if (idx >= am.mNumVertices) {
          fail(path, "face " + std::to_string(f) + " uses vertex " + std::to_string(idx) +
                         " but the mesh has " + std::to_string(am.mNumVertices) + " vertices");
        }
        t[static_cast<std::size_t>(k)] = offset + idx;
      }
      mesh.faces.push_back(t);
    }
  }
  return mesh;
}

// Joins vertices with bit-identical positions (STL and assimp emit one vertex per corner).
// Done here rather than by assimp, whose welding merges NaN vertices with anything.
void weld_identical_vertices(TriangleMesh& mesh) {
  struct Hash {
    std::size_t operator()(const Vector3& v) const {
      std::size_t h = 0;
      for (int k = 0; k < 3; ++k)
        h = h * 1000003u ^ std::hash<double>()(v[k] == 0.0 ? 0.0 : v[k]);  // -0 == +0
      return h;
    }
  };
  std::unordered_map<Vector3, std::uint32_t, Hash> index;
  std::vector<std::uint32_t> remap(mesh.vertices.size());
  std::vector<Vector3> unique;
  for (std::size_t i = 0; i < mesh.vertices.size(); ++i) {
    const auto [it, inserted] =
        index.try_emplace(mesh.vertices[i], static_cast<std::uint32_t>(unique.size()));
    if (inserted) unique.push_back(mesh.vertices[i]);
    remap[i] = it->second;
  }
  for (auto& f : mesh.faces) {
    for (auto& i : f) i = remap[i];
  }
  mesh.vertices = std::move(unique);
}

TriangleMesh import_with_assimp(const std::string& path) {
  Assimp::Importer importer;
  const unsigned flags =
      aiProcess_Triangulate | aiProcess_PreTransformVertices | aiProcess_ValidateDataStructure;
  const aiScene* scene = importer.ReadFile(path, flags);
  if (scene == nullptr) fail(path, std::string("cannot import: ") + importer.GetErrorString());
  if ((scene->mFlags & AI_SCENE_FLAGS_INCOMPLETE) != 0 || scene->mNumMeshes == 0) {
    fail(path, "file contains no mesh");
  }
  return from_scene(*scene, path);
}

}  // namespace

TriangleMesh load_mesh(const std::string& path, const MeshLoadOptions& options) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) fail(path, "no such file");
  if (std::filesystem::file_size(path, ec) == 0) fail(path, "file is empty");

  TriangleMesh mesh =
      lower_extension(path) == ".off" ? detail::read_off(path) : import_with_assimp(path);
  try {
    validate_mesh(mesh, "mesh '" + path + "'");
  } catch (const std::invalid_argument& e) {
    throw std::runtime_error(e.what());
  }
  weld_identical_vertices(mesh);
  remove_degenerate_faces(mesh);
  if (mesh.faces.empty()) fail(path, "all faces are degenerate");

  if (options.scale != 1.0) scale_mesh(mesh, options.scale);
  if (options.largest_dimension) rescale_to_largest_dimension(mesh, *options.largest_dimension);
  if (options.recenter) recenter_bounding_box(mesh);
  return mesh;
}

void save_mesh(const TriangleMesh& mesh, const std::string& path) {
  const std::string ext = lower_extension(path);
  if (ext != ".off" && ext != ".ply") {
    throw std::runtime_error("save_mesh '" + path + "': unsupported extension (use .off or .ply)");
  }
  std::ofstream out(path);
  if (!out) throw std::runtime_error("save_mesh '" + path + "': cannot open for writing");
  out << std::setprecision(17);
  if (ext == ".off") {
    out << "OFF\n" << mesh.vertices.size() << ' ' << mesh.faces.size() << " 0\n";
  } else {
    out << "ply\nformat ascii 1.0\nelement vertex " << mesh.vertices.size()
        << "\nproperty double x\nproperty double y\nproperty double z\nelement face "
        << mesh.faces.size() << "\nproperty list uchar int vertex_indices\nend_header\n";
  }
  for (const auto& v : mesh.vertices) out << v.x() << ' ' << v.y() << ' ' << v.z() << '\n';
  for (const auto& f : mesh.faces) out << "3 " << f[0] << ' ' << f[1] << ' ' << f[2] << '\n';
  out.flush();
  if (!out) throw std::runtime_error("save_mesh '" + path + "': write failed");
}

}  // namespace vtloc::geometry
