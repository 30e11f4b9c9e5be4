#pragma once
// Fingertip contacts as a robot senses them. Which fingertips touch the object comes from the
// physics engine's contacts (like a fingertip skin); where they touch is computed from the hand's
// forward kinematics at the encoder readings, which may carry offsets (the visuo-tactile mismatch).
//
// Convention for the measured point: the fingertip sphere centre from kinematics, moved by the tip
// radius along the contact direction as the skin senses it (the true contact direction expressed
// in the fingertip's own frame, then mapped through the kinematic fingertip orientation). With
// zero offsets this is the true contact point up to the contact's penetration.
#include <memory>
#include <random>
#include <vector>

#include "vtloc/sim/world.h"

namespace vtloc::sim {

struct ContactSensorConfig {
  /// Added to the true joint positions to give the encoder readings used by the kinematics
  /// (wrist slides in m, yaw and finger flexions in rad). Zero: perfect kinematics.
  HandJoints encoder_offset;
  /// A contact counts while the surfaces are closer than this (m); 0 = touching or penetrating.
  double distance_threshold = 0.0;
  bool include_thumb = false;  // the thesis excluded the thumb's contacts
  // The skin (sim::WorldErrors, category skin; all off by default):
  /// Taxel pitch on the fingertip (m): a contact is reported at the centre of the nearest of
  /// round(4πr²/pitch²) taxels spread evenly over the tip sphere; 0 = the exact point.
  double taxel_pitch = 0.0;
  double noise = 0.0;                 // m, σ per coordinate of a reported point
  double miss_probability = 0.0;      // per touching fingertip and reading
  double spurious_probability = 0.0;  // per free fingertip and reading: a contact at a taxel
  double force_threshold = 0.0;       // N: a contact with a smaller normal force is not felt
  std::uint64_t seed = 1;             // the skin's random draws
};

class ContactSensor {
 public:
  ContactSensor(const World& world, ContactSensorConfig config);
  ~ContactSensor();
  ContactSensor(const ContactSensor&) = delete;
  ContactSensor& operator=(const ContactSensor&) = delete;

  /// The contacts now, their points from the kinematics at `encoders` (the robot's encoder
  /// readings, e.g. robot::SimulatedEncoders'), or at the true joints plus the configured offset.
  Contacts read(const World& world, const HandJoints& encoders);
  Contacts read(const World& world) { return read(world, this->encoders(world)); }
  /// Fingertip centres (root frame) from kinematics at the given encoder readings, all fingers.
  std::array<Vector3, kFingerCount> kinematic_fingertips(const World& world,
                                                         const HandJoints& encoders);
  std::array<Vector3, kFingerCount> kinematic_fingertips(const World& world) {
    return kinematic_fingertips(world, encoders(world));
  }
  /// The encoder readings the kinematics uses (true joints + offset).
  HandJoints encoders(const World& world) const;
  const ContactSensorConfig& config() const { return config_; }
  /// The taxel centres' directions in a fingertip's own frame (empty without taxels).
  const std::vector<Vector3>& taxel_directions() const { return taxels_; }

 private:
  struct Kinematics;
  ContactSensorConfig config_;
  std::unique_ptr<Kinematics> kin_;
  std::vector<Vector3> taxels_;
  std::mt19937_64 rng_;
};

}  // namespace vtloc::sim
