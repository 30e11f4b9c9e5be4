#pragma once
// Helpers shared by the sim tests: an exact box distance (independent of libs/sim and of the
// mesh code) and a small closed-loop rig (world + contact sensor + libs/control controller at 100
// Hz).
#include <algorithm>
#include <array>
#include <cmath>

#include "vtloc/control/hand_controller.h"
#include "vtloc/robot/simulated_robot.h"
#include "vtloc/sim/contact_sensor.h"

namespace vtloc::sim::test {

/// Distance from a root-frame point to the surface of an s.x × s.y × s.z box at `pose`.
inline double box_surface_distance(const Pose& pose, const Vector3& size, const Vector3& p_root) {
  const Vector3 q = pose.inverse_transform(p_root).cwiseAbs() - size / 2;
  const double outside = q.cwiseMax(0.0).norm();
  const double inside = std::min(q.maxCoeff(), 0.0);
  return std::abs(outside + inside);
}

/// Outward normal of the box face closest to a root-frame point (root frame).
inline Vector3 box_face_normal(const Pose& pose, const Vector3& size, const Vector3& p_root) {
  const Vector3 q = pose.inverse_transform(p_root);
  int best = 0;
  double best_gap = 1e9;
  for (int i = 0; i < 3; ++i) {
    const double gap = std::abs(std::abs(q[i]) - size[i] / 2);
    if (gap < best_gap) {
      best_gap = gap;
      best = i;
    }
  }
  Vector3 n = Vector3::Zero();
  n[best] = q[best] > 0 ? 1.0 : -1.0;
  return pose.orientation * n;
}

inline const Vector3 kThesisBox{0.24, 0.17, 0.055};

struct Rig {
  World world;
  ContactSensor sensor;
  control::HandController controller;
  control::ControlOutput last;
  Contacts contacts;

  explicit Rig(const Scenario& s, control::ControllerConfig c = {}, ContactSensorConfig k = {})
      : world(s), sensor(world, k), controller(s.hand.geometry, c, s.object.mesh) {}

  /// The 100 Hz loop until the controller is idle or `limit` seconds pass.
  void run(double limit) {
    const double end = world.time() + limit;
    robot::SimulatedEncoders encoders(sensor.config().encoder_offset);
    while (world.time() < end) {
      encoders.update(world);
      contacts = sensor.read(world, encoders.reading());
      last = controller.update(robot::simulated_state(world, encoders, contacts));
      world.set_hand_command(robot::simulated_command(last.command, encoders));
      world.step(5);
      if (controller.idle()) break;
    }
    contacts = sensor.read(world);
  }
};

}  // namespace vtloc::sim::test
