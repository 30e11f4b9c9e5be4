#pragma once
// Everything that defines a simulated world: frames, table, object, hand and physics settings.
#include <cstdint>
#include <string>

#include "vtloc/geometry/triangle_mesh.h"
#include "vtloc/sim/types.h"

namespace vtloc::sim {

struct TableConfig {
  /// Centre of the top surface in the world frame; the top is horizontal.
  Vector3 top_centre_world{0.45, 0.0, 0.50};
  double length = 1.0;  // along world x
  double width = 0.8;   // along world y
  double thickness = 0.03;
  /// Sliding friction of the object on the table (the thesis used 0.1 for the table).
  double friction = 0.1;
  /// Relative RMS variation of the friction along the table (a smooth random field drawn from
  /// Scenario::seed with this correlation length, m); 0 = uniform.
  double friction_variation = 0.0;
  double friction_length = 0.05;
  /// Static over kinetic friction: while the object slides slower than `stick_speed` (m/s) the
  /// table holds it with `friction × static_friction_ratio` (stick–slip when > 1).
  double static_friction_ratio = 1.0;
  double stick_speed = 0.002;
};

struct ObjectConfig {
  std::string name = "object";
  /// Object model in its own frame (metres). For collisions MuJoCo uses the convex hull of the
  /// mesh: exact for boxes, a good approximation for bottles, wrong for concave shapes. Rays (the
  /// depth camera) hit the actual triangles.
  geometry::TriangleMesh mesh;
  double mass = 0.8;  // kg; inertia follows from the mesh volume at uniform density
  /// Collide with the convex slabs of a layered mesh (solids of revolution, prisms: exact) instead
  /// of the convex hull of the whole mesh, which fills in concavities such as a bottle's neck (the
  /// fingertips then rest a few mm off the true surface). Off by default: the hook approach's
  /// fingers can pass beside a narrow neck that the hull made wide.
  bool layered_collision = false;
  /// Friction of the fingertips on the object (MuJoCo takes the larger of the two geoms' values).
  double friction = 1.0;
  /// Initial pose in the root frame. Its height is adjusted so that the lowest vertex rests on
  /// the table (plus `drop_height`) when `place_on_table` is set.
  Pose initial_pose;
  bool place_on_table = true;
  double drop_height = 0.0005;
};

struct HandConfig {
  HandGeometry geometry;
  HandJoints initial;               // encoders at start (also the "home" pose)
  double slide_stiffness = 3000.0;  // N/m, position servo of the wrist slides
  double slide_damping = 75.0;      // N s/m, velocity servo (tracks the commanded velocity)
  double slide_armature = 0.2;      // kg, reflected inertia of the "arm"
  double yaw_stiffness = 30.0;      // N m/rad
  double yaw_damping = 0.6;         // N m s/rad
  double yaw_armature = 0.002;      // kg m^2
  double finger_stiffness = 0.5;    // N m/rad
  double finger_damping = 0.02;     // N m s/rad (joint damping, integrated implicitly)
  double finger_armature = 2e-4;    // kg m^2
  double finger_max_torque = 0.3;   // N m
  bool gravity_compensation = true;
  /// Friction of the fingertips (MuJoCo takes the larger of a fingertip's and the object's, so
  /// the fingertips slide on the object only when both are low).
  double fingertip_friction = 1.0;
  /// The Cartesian controller: the wrist's reference follows the commanded one through a
  /// first-order lag of this time constant (s; 0 = none), plus a slowly varying position error
  /// (an Ornstein–Uhlenbeck process of σ `tracking_error` m and correlation `tracking_error_time`
  /// s, drawn from Scenario::seed).
  double reference_lag = 0.0;
  double tracking_error = 0.0;
  double tracking_error_time = 0.5;
};

struct Scenario {
  /// Pose of the robot root frame in the world. The thesis: (0, 0, 0.6), yaw pi.
  Pose root_in_world;
  TableConfig table;
  ObjectConfig object;
  HandConfig hand;
  double timestep = 0.002;  // s
  /// Record the object's ground-truth pose at every physics step.
  bool record_ground_truth = true;
  /// Seeds the world's own random models (the friction field, the controller's tracking error).
  std::uint64_t seed = 1;
};

/// The thesis set-up with the given object: robot at (0, 0, 0.6) yaw pi in the world, table top
/// at 0.50 m (the thesis's shelf), the object about 0.40 m in front of the root, yaw 2.17 rad in
/// the root frame (the thesis's -0.97 rad in the world), hand at its home pose away from the
/// object.
Scenario thesis_scenario(const geometry::TriangleMesh& object_mesh, double object_mass = 0.8);

/// One trial's world of the experiments: the object's thesis pose moved by up to ±2 cm in x and
/// y and turned by up to ±10° in yaw, each times `scale`, drawn uniformly from `seed`, so that
/// vtloc-experiment and vtloc-simulator build the same world from the same seed.
void perturb_thesis_pose(Scenario& scenario, std::uint64_t seed, double scale);

/// An axis-aligned box mesh centred at the origin (12 triangles, outward CCW faces).
geometry::TriangleMesh box_mesh(double size_x, double size_y, double size_z);

/// The hand's home joints of the thesis scenario: wrist to the right of and above the object.
HandJoints home_joints();

}  // namespace vtloc::sim
