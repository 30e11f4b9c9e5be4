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

#include "vtloc/sim/world.h"

namespace vtloc::sim {

struct ContactSensorConfig {
  /// Added to the true joint positions to give the encoder readings used by the kinematics
  /// (wrist slides in m, yaw and finger flexions in rad). Zero: perfect kinematics.
  HandJoints encoder_offset;
  /// A contact counts while the surfaces are closer than this (m); 0 = touching or penetrating.
  double distance_threshold = 0.0;
  bool include_thumb = false;  // the thesis excluded the thumb's contacts
};

class ContactSensor {
 public:
  ContactSensor(const World& world, ContactSensorConfig config);
  ~ContactSensor();
  ContactSensor(const ContactSensor&) = delete;
  ContactSensor& operator=(const ContactSensor&) = delete;

  Contacts read(const World& world);
  /// Fingertip centres (root frame) from kinematics at the offset encoders, all fingers.
  std::array<Vector3, kFingerCount> kinematic_fingertips(const World& world);
  /// The encoder readings the kinematics uses (true joints + offset).
  HandJoints encoders(const World& world) const;
  const ContactSensorConfig& config() const { return config_; }

 private:
  struct Kinematics;
  ContactSensorConfig config_;
  std::unique_ptr<Kinematics> kin_;
};

}  // namespace vtloc::sim
