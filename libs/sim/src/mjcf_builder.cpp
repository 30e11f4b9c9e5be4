#include "mjcf_builder.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <set>
#include <sstream>
#include <stdexcept>

#include "frames.h"

namespace vtloc::sim::detail {

namespace {

// Collision bits: hand geoms (contype 2) only hit the object (conaffinity 2); the table touches
// the object only through an explicit pair, so its friction is exactly the configured one.
constexpr int kHandContype = 2;

std::string vec(const Vector3& v) {
  std::ostringstream s;
  s.precision(17);
  s << v.x() << ' ' << v.y() << ' ' << v.z();
  return s.str();
}

std::string quat(const Eigen::Quaterniond& q) {
  std::ostringstream s;
  s.precision(17);
  s << q.w() << ' ' << q.x() << ' ' << q.y() << ' ' << q.z();
  return s.str();
}

void write_mesh_asset(std::ostringstream& x, const geometry::TriangleMesh& mesh) {
  if (mesh.vertices.size() < 4 || mesh.faces.empty()) {
    throw std::invalid_argument("sim scenario: object mesh needs at least 4 vertices and 1 face");
  }
  x << "    <mesh name=\"object_mesh\" vertex=\"";
  for (const auto& v : mesh.vertices) x << vec(v) << ' ';
  x << "\" face=\"";
  for (const auto& f : mesh.faces) {
    for (auto i : f) {
      if (i >= mesh.vertices.size()) {
        throw std::invalid_argument("sim scenario: object mesh face index out of range");
      }
      x << i << ' ';
    }
  }
  x << "\"/>\n";
}

void write_piece_assets(std::ostringstream& x, const geometry::TriangleMesh& mesh,
                        const std::vector<std::vector<std::size_t>>& pieces) {
  for (std::size_t k = 0; k < pieces.size(); ++k) {
    x << "    <mesh name=\"" << kObjectPiece << k << "\" vertex=\"";
    for (std::size_t i : pieces[k]) x << vec(mesh.vertices[i]) << ' ';
    x << "\"/>\n";
  }
}

void write_finger(std::ostringstream& x, const Scenario& s, Finger f) {
  const HandGeometry& h = s.hand.geometry;
  const HandConfig& c = s.hand;
  const FingerGeometry& g = h.finger(f);
  const std::string name(finger_name(f));
  auto joint = [&](int link) {
    x << "<joint name=\"" << joint_name(f, link) << "\" type=\"hinge\" axis=\"0 -1 0\" range=\""
      << h.flexion_min << ' ' << h.flexion_max << "\" damping=\"" << c.finger_damping
      << "\" armature=\"" << c.finger_armature << "\"/>\n";
  };
  auto capsule = [&](double length) {
    x << "<geom type=\"capsule\" fromto=\"0 0 0 " << -length << " 0 0\" size=\"" << h.phalanx_radius
      << "\" mass=\"" << h.phalanx_mass << "\" friction=\"" << c.fingertip_friction
      << " 0.005 0.0001\" contype=\"" << kHandContype
      << "\" conaffinity=\"0\" rgba=\"0.8 0.7 0.6 1\"/>\n";
  };
  x << "        <body name=\"" << name << "_proximal\" pos=\"" << vec(g.base) << "\">\n          ";
  joint(0);
  x << "          ";
  capsule(g.proximal_length);
  x << "          <body name=\"" << name << "_distal\" pos=\"" << -g.proximal_length
    << " 0 0\">\n            ";
  joint(1);
  x << "            ";
  capsule(g.distal_length);
  x << "            <geom name=\"" << tip_geom_name(f) << "\" type=\"sphere\" pos=\""
    << -g.distal_length << " 0 0\" size=\"" << h.tip_radius << "\" mass=\"" << h.tip_mass
    << "\" friction=\"" << c.fingertip_friction << " 0.005 0.0001\" contype=\"" << kHandContype
    << "\" conaffinity=\"0\" rgba=\"0.9 0.5 0.3 1\"/>\n";
  x << "          </body>\n        </body>\n";
}

}  // namespace

std::vector<std::vector<std::size_t>> convex_slabs(const geometry::TriangleMesh& mesh) {
  constexpr std::size_t kMaxLayers = 64;
  constexpr double kTolerance = 1e-9;  // m: vertex heights closer than this are one layer
  std::vector<double> heights;
  for (const auto& v : mesh.vertices) heights.push_back(v.z());
  std::sort(heights.begin(), heights.end());
  std::vector<double> layers;
  for (double z : heights) {
    if (layers.empty() || z - layers.back() > kTolerance) layers.push_back(z);
    if (layers.size() > kMaxLayers) return {};
  }
  if (layers.size() < 3) return {};
  auto layer_of = [&](double z) {
    const auto it = std::lower_bound(layers.begin(), layers.end(), z - kTolerance);
    return static_cast<std::size_t>(it - layers.begin());
  };
  std::vector<std::set<std::size_t>> slabs(layers.size() - 1);
  for (const auto& f : mesh.faces) {
    std::size_t lo = layers.size(), hi = 0;
    for (auto i : f) {
      const std::size_t l = layer_of(mesh.vertices[i].z());
      lo = std::min(lo, l);
      hi = std::max(hi, l);
    }
    if (lo == hi) continue;       // horizontal: covered by the slabs above or below
    if (hi != lo + 1) return {};  // spans several heights: not layered
    slabs[lo].insert(f.begin(), f.end());
  }
  std::vector<std::vector<std::size_t>> out;
  for (const auto& s : slabs) {
    if (s.size() < 4) return {};  // MuJoCo needs a solid hull per piece
    out.emplace_back(s.begin(), s.end());
  }
  return out;
}

std::string tip_geom_name(Finger finger) { return std::string(finger_name(finger)) + "_tip"; }

std::string joint_name(Finger finger, int link) {
  return std::string(finger_name(finger)) + (link == 0 ? "_proximal" : "_distal");
}

Pose initial_object_pose_world(const Scenario& s) {
  Pose world = compose(s.root_in_world, s.object.initial_pose);
  if (s.object.place_on_table) {
    double lowest = std::numeric_limits<double>::infinity();
    for (const auto& v : s.object.mesh.vertices) lowest = std::min(lowest, world.transform(v).z());
    world.position.z() += s.table.top_centre_world.z() + s.object.drop_height - lowest;
  }
  return world;
}

std::string build_mjcf(const Scenario& s) {
  if (!(s.timestep > 0.0)) throw std::invalid_argument("sim scenario: timestep must be > 0");
  if (!(s.object.mass > 0.0)) throw std::invalid_argument("sim scenario: object mass must be > 0");
  const TableConfig& t = s.table;
  const HandConfig& c = s.hand;
  std::ostringstream x;
  x.precision(17);
  x << "<mujoco model=\"vtloc_world\">\n"
    << "  <compiler angle=\"radian\" autolimits=\"true\"/>\n"
    << "  <option timestep=\"" << s.timestep << "\" cone=\"elliptic\" impratio=\"5\">\n"
    << "    <flag multiccd=\"enable\"/>\n  </option>\n"
    << "  <size njmax=\"2000\" nconmax=\"400\"/>\n"
    << "  <asset>\n";
  write_mesh_asset(x, s.object.mesh);
  const auto pieces = s.object.layered_collision ? convex_slabs(s.object.mesh)
                                                 : std::vector<std::vector<std::size_t>>{};
  write_piece_assets(x, s.object.mesh, pieces);
  x << "  </asset>\n  <worldbody>\n";
  x << "    <geom name=\"floor\" type=\"plane\" size=\"3 3 0.1\" contype=\"0\" conaffinity=\"0\" "
       "rgba=\"0.5 0.5 0.5 1\"/>\n";
  const Vector3 table_centre = t.top_centre_world - Vector3(0, 0, t.thickness / 2);
  x << "    <geom name=\"" << kTableGeom << "\" type=\"box\" pos=\"" << vec(table_centre)
    << "\" size=\"" << t.length / 2 << ' ' << t.width / 2 << ' ' << t.thickness / 2
    << "\" contype=\"0\" conaffinity=\"0\" rgba=\"0.6 0.45 0.3 1\"/>\n";
  const Pose obj = initial_object_pose_world(s);
  x << "    <body name=\"" << kObjectBody << "\" pos=\"" << vec(obj.position) << "\" quat=\""
    << quat(obj.orientation) << "\">\n"
    << "      <freejoint name=\"object_free\"/>\n"
    << "      <geom name=\"" << kObjectGeom << "\" type=\"mesh\" mesh=\"object_mesh\" mass=\""
    << s.object.mass << "\" friction=\"" << s.object.friction << " 0.005 0.0001\" contype=\"0\" "
    << "conaffinity=\"" << (pieces.empty() ? kHandContype : 0) << "\" rgba=\"0.9 0.6 0.2 1\"/>\n";
  // The pieces collide instead of the hull; the mesh geom above keeps the mass and inertia.
  for (std::size_t k = 0; k < pieces.size(); ++k) {
    x << "      <geom name=\"" << kObjectPiece << k << "\" type=\"mesh\" mesh=\"" << kObjectPiece
      << k << "\" mass=\"1e-6\" friction=\"" << s.object.friction
      << " 0.005 0.0001\" contype=\"0\" conaffinity=\"" << kHandContype << "\" group=\""
      << kPieceGroup << "\" rgba=\"0.9 0.6 0.2 0\"/>\n";
  }
  x << "    </body>\n";
  x << "    <body name=\"root\" pos=\"" << vec(s.root_in_world.position) << "\" quat=\""
    << quat(s.root_in_world.orientation) << "\">\n"
    << "      <body name=\"" << kWristBody << "\">\n";
  const char* axes[3] = {"1 0 0", "0 1 0", "0 0 1"};
  const char* slide_names[3] = {"wrist_x", "wrist_y", "wrist_z"};
  for (int i = 0; i < 3; ++i) {
    x << "        <joint name=\"" << slide_names[i] << "\" type=\"slide\" axis=\"" << axes[i]
      << "\" armature=\"" << c.slide_armature << "\"/>\n";
  }
  x << "        <joint name=\"wrist_yaw\" type=\"hinge\" axis=\"0 0 1\" armature=\""
    << c.yaw_armature << "\"/>\n";
  x << "        <geom name=\"palm\" type=\"box\" pos=\"" << vec(c.geometry.palm_centre)
    << "\" size=\"" << vec(c.geometry.palm_half_size) << "\" mass=\"" << c.geometry.palm_mass
    << "\" contype=\"" << kHandContype << "\" conaffinity=\"0\" rgba=\"0.8 0.7 0.6 1\"/>\n";
  for (Finger f : kAllFingers) write_finger(x, s, f);
  x << "      </body>\n    </body>\n  </worldbody>\n";
  x << "  <contact>\n";
  auto table_pair = [&](const std::string& geom) {
    x << "    <pair geom1=\"" << kTableGeom << "\" geom2=\"" << geom
      << "\" condim=\"3\" friction=\"" << t.friction << ' ' << t.friction
      << " 0.005 0.0001 0.0001\"/>\n";
  };
  if (pieces.empty()) table_pair(kObjectGeom);
  for (std::size_t k = 0; k < pieces.size(); ++k) table_pair(kObjectPiece + std::to_string(k));
  // An object pushed off the table lands on the floor instead of falling for ever (its pose
  // then stays finite, and `reset` brings it back).
  auto floor_pair = [&](const std::string& geom) {
    x << "    <pair geom1=\"floor\" geom2=\"" << geom << "\" condim=\"3\" friction=\"0.5 0.5 0.005 "
      << "0.0001 0.0001\"/>\n";
  };
  if (pieces.empty()) floor_pair(kObjectGeom);
  for (std::size_t k = 0; k < pieces.size(); ++k) floor_pair(kObjectPiece + std::to_string(k));
  x << "  </contact>\n";
  x << "  <actuator>\n";
  for (int i = 0; i < 3; ++i) {
    x << "    <position name=\"" << slide_names[i] << "_pos\" joint=\"" << slide_names[i]
      << "\" kp=\"" << c.slide_stiffness << "\"/>\n";
  }
  x << "    <position name=\"wrist_yaw_pos\" joint=\"wrist_yaw\" kp=\"" << c.yaw_stiffness
    << "\"/>\n";
  for (int i = 0; i < 3; ++i) {
    x << "    <velocity name=\"" << slide_names[i] << "_vel\" joint=\"" << slide_names[i]
      << "\" kv=\"" << c.slide_damping << "\"/>\n";
  }
  x << "    <velocity name=\"wrist_yaw_vel\" joint=\"wrist_yaw\" kv=\"" << c.yaw_damping
    << "\"/>\n";
  for (Finger f : kAllFingers) {
    for (int link = 0; link < 2; ++link) {
      x << "    <position name=\"" << joint_name(f, link) << "_pos\" joint=\""
        << joint_name(f, link) << "\" kp=\"" << c.finger_stiffness << "\" forcerange=\""
        << -c.finger_max_torque << ' ' << c.finger_max_torque << "\"/>\n";
    }
  }
  x << "  </actuator>\n</mujoco>\n";
  return x.str();
}

}  // namespace vtloc::sim::detail
