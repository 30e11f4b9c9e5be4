#pragma once
// World internals shared with the sensors of this library.
#include <mujoco/mujoco.h>

#include <array>
#include <memory>
#include <string>
#include <vector>

#include "vtloc/sim/world.h"
#include "world_models.h"

namespace vtloc::sim {

struct World::Impl {
  /// Unique per world made in this process (a later world may reuse a dead one's address).
  std::uint64_t id = 0;
  Scenario scenario;
  std::string xml;
  mjModel* model = nullptr;
  mjData* data = nullptr;
  Pose root_in_world;
  Pose world_in_root;
  int object_body = -1;
  int object_geom = -1;
  /// Geoms of the object that collide: object_geom itself, or its convex pieces.
  std::vector<int> object_collision_geoms;
  bool is_object_collision_geom(int geom) const {
    for (int g : object_collision_geoms) {
      if (g == geom) return true;
    }
    return false;
  }
  /// mj_ray geom groups of the cameras: every group but that of the collision pieces.
  std::array<mjtByte, mjNGROUP> ray_groups{1, 1, 1, 0, 1, 1};
  int object_qpos = -1;             // freejoint: position (3) then quaternion w x y z (4)
  int object_dof = -1;              // linear (3) then angular (3, body frame)
  std::array<int, 4> wrist_qpos{};  // x, y, z, yaw
  std::array<int, 4> wrist_dof{};
  std::array<std::array<int, 2>, kFingerCount> finger_qpos{};
  std::array<std::array<int, 2>, kFingerCount> finger_dof{};
  std::array<int, kFingerCount> tip_geom{};
  std::vector<int> hand_dofs;
  int first_actuator_pos = 0;  // wrist pos (4), wrist vel (4), fingers (8)
  HandCommand command;
  std::vector<TimedPose> ground_truth;
  /// The controller's lag and tracking error between `command` and the servos' references.
  std::unique_ptr<detail::ControllerReference> reference;
  /// Contact pairs of the table with the object (their friction follows the friction model).
  std::vector<int> table_pairs;
  detail::FrictionField friction_field;
  bool friction_model = false;  // variation or stick–slip configured

  ~Impl();

  Vector3 to_root(const mjtNum* world_point) const {
    return world_in_root.transform(Vector3(world_point[0], world_point[1], world_point[2]));
  }
  Vector3 direction_to_root(const mjtNum* world_dir) const {
    return world_in_root.orientation * Vector3(world_dir[0], world_dir[1], world_dir[2]);
  }
  Vector3 to_world(const Vector3& root_point) const { return root_in_world.transform(root_point); }
  /// Reads the hand joints from any mjData of this model (e.g. a kinematics copy).
  HandJoints read_joints(const mjData* d) const;
  /// Writes the hand joints into any mjData of this model.
  void write_joints(mjData* d, const HandJoints& joints) const;
  Pose object_pose_now() const;
  /// The servos' references for this step: the command through the controller's model.
  void set_controls();
  /// The table's friction for this step: the field at the object's position, stick or slide.
  void set_table_friction();
  double table_friction_now() const;
};

}  // namespace vtloc::sim
