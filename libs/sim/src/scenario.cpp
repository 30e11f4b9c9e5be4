#include "vtloc/sim/scenario.h"

#include <numbers>
#include <random>

namespace vtloc::sim {

geometry::TriangleMesh box_mesh(double size_x, double size_y, double size_z) {
  geometry::TriangleMesh mesh;
  const double hx = size_x / 2, hy = size_y / 2, hz = size_z / 2;
  for (int i = 0; i < 8; ++i) {
    mesh.vertices.emplace_back((i & 1) ? hx : -hx, (i & 2) ? hy : -hy, (i & 4) ? hz : -hz);
  }
  // Two triangles per face, counter-clockwise seen from outside.
  mesh.faces = {{0, 2, 3}, {0, 3, 1},   // -z
                {4, 5, 7}, {4, 7, 6},   // +z
                {0, 1, 5}, {0, 5, 4},   // -y
                {2, 6, 7}, {2, 7, 3},   // +y
                {0, 4, 6}, {0, 6, 2},   // -x
                {1, 3, 7}, {1, 7, 5}};  // +x
  return mesh;
}

HandJoints home_joints() {
  HandJoints joints;
  joints.wrist = {-0.25, 0.27, 0.11};
  joints.yaw = 0.0;
  for (auto& f : joints.flexion) f = {0.17, 0.17};
  joints.finger(Finger::thumb) = {0.0, 0.0};  // parked straight, above the others
  return joints;
}

Scenario thesis_scenario(const geometry::TriangleMesh& object_mesh, double object_mass) {
  Scenario s;
  s.root_in_world.position = {0.0, 0.0, 0.6};
  s.root_in_world.orientation = Eigen::AngleAxisd(std::numbers::pi, Vector3::UnitZ());
  s.object.mesh = object_mesh;
  s.object.mass = object_mass;
  s.object.initial_pose.position = {-0.40, 0.0, 0.0};  // z set by place_on_table
  s.object.initial_pose.orientation = Eigen::AngleAxisd(2.17, Vector3::UnitZ());
  s.hand.initial = home_joints();
  return s;
}

void perturb_thesis_pose(Scenario& s, std::uint64_t seed, double scale) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  const double dy = 0.02 * scale * unit(rng);  // drawn first: the order the README's runs used
  const double dx = 0.02 * scale * unit(rng);
  s.object.initial_pose.position += Vector3(dx, dy, 0.0);
  s.object.initial_pose.orientation = Eigen::AngleAxisd(
      2.17 + 10.0 * scale * unit(rng) * std::numbers::pi / 180.0, Vector3::UnitZ());
}

}  // namespace vtloc::sim
