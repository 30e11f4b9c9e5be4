#pragma once
// The simulated world: a MuJoCo model built from a Scenario (table, object on a free joint, the
// right hand of hand_model.h), stepped at a fixed timestep. MuJoCo stays behind this interface.
#include <memory>
#include <string>
#include <vector>

#include "vtloc/sim/scenario.h"

namespace vtloc::sim {

/// Joint references for the hand's servos. Wrist slides and yaw track position and velocity
/// (feed-forward, so a moving reference is followed without lag); fingers track positions.
struct HandCommand {
  HandJoints position;
  Vector3 wrist_velocity = Vector3::Zero();  // root frame, m/s
  double yaw_rate = 0.0;                     // rad/s
};

class World {
 public:
  /// Builds and compiles the model; throws std::runtime_error with MuJoCo's message on failure.
  explicit World(Scenario scenario);
  ~World();
  World(const World&) = delete;
  World& operator=(const World&) = delete;
  World(World&&) noexcept;
  World& operator=(World&&) noexcept;

  const Scenario& scenario() const;
  /// The generated MJCF text (for inspection or loading into MuJoCo's viewer).
  const std::string& mjcf() const;

  double time() const;
  double timestep() const;
  /// Advances the physics by `steps` timesteps with the current hand command.
  void step(int steps = 1);
  /// Steps until time() >= t (no step if already there).
  void run_until(double t);

  void set_hand_command(const HandCommand& command);
  const HandCommand& hand_command() const;
  /// True joint positions of the hand (ideal encoders).
  HandJoints hand_joints() const;
  /// True joint velocities of the hand (m/s for the wrist slides, rad/s for yaw and fingers).
  HandJoints hand_joint_velocities() const;
  /// True fingertip sphere centres (root frame), from the physics state.
  Vector3 fingertip_centre(Finger finger) const;

  /// Ground truth: object frame -> root frame, now.
  Pose object_pose() const;
  /// Whether the object's centre is above the table's top (within its length and width, and
  /// no lower than 5 cm under the top): false once it was pushed off.
  bool object_on_table() const;
  /// Linear velocity of the object frame origin and angular velocity, root frame.
  Vector3 object_linear_velocity() const;
  Vector3 object_angular_velocity() const;
  /// The object's pose after every step since construction (if scenario.record_ground_truth).
  const std::vector<TimedPose>& ground_truth() const;
  void clear_ground_truth();

  Pose root_in_world() const;
  /// An external force on the object's centre of mass (root frame, N), held until changed: a
  /// disturbance, or a probe of the friction model.
  void apply_object_force(const Vector3& force);
  /// The object–table friction coefficient of the last step (TableConfig's friction model).
  double table_friction() const;
  /// The wrist references the servos tracked in the last step (the command through the
  /// Cartesian controller's lag and tracking error, HandConfig).
  HandCommand servo_reference() const;

  struct Impl;
  /// Internal access for the sensors of this library (not part of the stable API).
  const Impl& impl() const { return *impl_; }

 private:
  std::unique_ptr<Impl> impl_;
};

}  // namespace vtloc::sim
