#pragma once
// Geometry and analytic forward kinematics of the (simulated) right hand. It lives here, below
// both libs/sim (which builds the physics from it) and libs/control (which plans with it), so the
// world and the controller agree on one description of the hand.
//
// The "arm" is reduced to four joints that carry the wrist: three slides along the root axes and
// a yaw hinge about the root z axis (x, y, z, yaw), the ideal result of a Cartesian arm
// controller. At yaw 0 the fingers point along root -x (away from the robot), the palm faces
// down, and flexing a finger curls its tip down and back towards the robot (a hook), which is how
// the hand drags an object towards the robot. Every finger has a proximal and a distal flexion
// hinge and a sphere fingertip; sizes are those of iCub's hand (tip radius 7 mm, phalanges
// 2-3 cm). The same numbers build the MuJoCo model, so the analytic kinematics and the physics
// agree by construction (a test checks it).
#include <array>
#include <cstdint>
#include <string_view>

#include "vtloc/geometry/pose.h"

namespace vtloc::geometry {

/// Fingers of the right hand. The numbering follows the thesis logs (0 thumb, 1 index,
/// 2 middle, 3 ring).
enum class Finger : std::uint8_t { thumb = 0, index = 1, middle = 2, ring = 3 };
inline constexpr std::size_t kFingerCount = 4;
inline constexpr std::array<Finger, kFingerCount> kAllFingers = {Finger::thumb, Finger::index,
                                                                 Finger::middle, Finger::ring};
std::string_view finger_name(Finger finger);

struct FingerGeometry {
  Vector3 base = Vector3::Zero();  // proximal joint, wrist frame (yaw 0)
  double proximal_length = 0.03;
  double distal_length = 0.024;
};

struct HandGeometry {
  Vector3 palm_centre{-0.04, 0.0, 0.0};  // wrist frame
  Vector3 palm_half_size{0.035, 0.035, 0.01};
  double phalanx_radius = 0.0055;
  double tip_radius = 0.007;
  double flexion_min = 0.0;     // rad
  double flexion_max = 1.75;    // rad (about 100 degrees)
  double palm_mass = 0.15;      // kg
  double phalanx_mass = 0.008;  // kg each
  double tip_mass = 0.004;      // kg each
  std::array<FingerGeometry, kFingerCount> fingers{{
      {{-0.020, -0.045, 0.008}, 0.026, 0.020},  // thumb (a side finger; parked in the experiments)
      {{-0.075, -0.021, 0.0}, 0.030, 0.024},    // index
      {{-0.075, 0.000, 0.0}, 0.032, 0.025},     // middle
      {{-0.075, 0.021, 0.0}, 0.030, 0.023},     // ring
  }};

  const FingerGeometry& finger(Finger f) const { return fingers[static_cast<std::size_t>(f)]; }
};

/// Joint positions of the hand (what the encoders read), SI units.
struct HandJoints {
  Vector3 wrist = Vector3::Zero();  // wrist position in the root frame (slides x, y, z)
  double yaw = 0.0;                 // rad, about root z
  /// Per finger: proximal and distal flexion (rad), indexed by Finger.
  std::array<std::array<double, 2>, kFingerCount> flexion{};

  std::array<double, 2>& finger(Finger f) { return flexion[static_cast<std::size_t>(f)]; }
  const std::array<double, 2>& finger(Finger f) const {
    return flexion[static_cast<std::size_t>(f)];
  }
};

/// Fingertip sphere centre in the root frame for the given joints.
Vector3 fingertip_position(const HandGeometry& hand, const HandJoints& joints, Finger finger);
/// Fingertip position relative to the wrist, expressed in the root frame.
Vector3 fingertip_offset(const HandGeometry& hand, const HandJoints& joints, Finger finger);
/// Unit vector the fingers point to when straight (root frame): Rz(yaw) * (-1, 0, 0).
Vector3 finger_direction(double yaw);

}  // namespace vtloc::geometry
