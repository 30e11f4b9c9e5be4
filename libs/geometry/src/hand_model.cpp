#include "vtloc/geometry/hand_model.h"

#include <cmath>

namespace vtloc::geometry {

std::string_view finger_name(Finger finger) {
  switch (finger) {
    case Finger::thumb:
      return "thumb";
    case Finger::index:
      return "index";
    case Finger::middle:
      return "middle";
    case Finger::ring:
      return "ring";
  }
  return "unknown";
}

namespace {
// A flexion of angle q about the hand's -y axis turns the straight finger direction (-1, 0, 0)
// into (-cos q, 0, -sin q): the tip goes down, then back towards the wrist.
Vector3 flexed(double q, double length) {
  return {-std::cos(q) * length, 0.0, -std::sin(q) * length};
}
}  // namespace

Vector3 fingertip_offset(const HandGeometry& hand, const HandJoints& joints, Finger finger) {
  const FingerGeometry& g = hand.finger(finger);
  const auto& q = joints.finger(finger);
  const Vector3 local =
      g.base + flexed(q[0], g.proximal_length) + flexed(q[0] + q[1], g.distal_length);
  return Eigen::AngleAxisd(joints.yaw, Vector3::UnitZ()) * local;
}

Vector3 fingertip_position(const HandGeometry& hand, const HandJoints& joints, Finger finger) {
  return joints.wrist + fingertip_offset(hand, joints, finger);
}

Vector3 finger_direction(double yaw) { return {-std::cos(yaw), -std::sin(yaw), 0.0}; }

}  // namespace vtloc::geometry
