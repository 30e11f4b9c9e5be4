#pragma once
// Visuo-tactile mismatch correction (thesis §6.3, with the full rigid transform). An auxiliary
// filter localises the object from the raw (kinematic) contact points, T_tac; the visual
// estimate is T_vis. At matching time the root-frame correction T_vis · T_tac⁻¹ maps raw contacts
// onto where vision sees them. Afterwards it depends on where the error sits:
//  * MismatchFrame::hand: the error moves with the hand (joint encoder offsets, arm kinematics):
//    the object-frame offset M = T_tac⁻¹ · T_vis is kept and raw points are corrected by
//    p' = T_tac,k · M · T_tac,k⁻¹ · p, following the auxiliary filter's current estimate T_tac,k
//    (the object moves with the hand that pushes it);
//  * MismatchFrame::root: the error is fixed in the root frame (camera or torso calibration):
//    p' = T_vis · T_tac⁻¹ · p with both estimates taken at matching time.
// Each is exact for its own kind of error; the other one is off by about 2·sin(θ/2)·|d| after a
// displacement d under a mismatch rotation θ (4.4 mm after a 5 cm push at 5°).
#include <vector>

#include "vtloc/geometry/pose.h"

namespace vtloc::mupf {

enum class MismatchFrame { hand, root };
const char* to_string(MismatchFrame f);

class MismatchCorrection {
 public:
  MismatchCorrection() = default;
  /// Store the mismatch between where touch (T_tac) and vision (T_vis) place the object.
  MismatchCorrection(const geometry::Pose& tactile_estimate, const geometry::Pose& visual_estimate,
                     MismatchFrame frame = MismatchFrame::hand);

  bool known() const { return known_; }
  void clear() { known_ = false; }
  MismatchFrame frame() const { return frame_; }
  /// Object-frame offset M = T_tac⁻¹ · T_vis.
  const geometry::Pose& offset() const { return offset_; }
  /// The root-frame correction at matching time, T_vis · T_tac⁻¹ (identity if none is known).
  geometry::Pose matched() const;
  /// Root-frame correction for the current auxiliary estimate: T_tac,k · M · T_tac,k⁻¹ (hand) or
  /// matched() (root, which ignores the current estimate).
  geometry::Pose correction(const geometry::Pose& tactile_estimate_now) const;
  /// Corrected copies of raw contact points (unchanged if no mismatch is known).
  std::vector<geometry::Vector3> correct(const std::vector<geometry::Vector3>& raw,
                                         const geometry::Pose& tactile_estimate_now) const;

 private:
  geometry::Pose offset_;
  geometry::Pose matched_;
  MismatchFrame frame_ = MismatchFrame::hand;
  bool known_ = false;
};

}  // namespace vtloc::mupf
