#pragma once
// Visuo-tactile mismatch correction (thesis §6.3, with the full rigid transform). An auxiliary
// filter localises the object from the raw (kinematic) contact points, T_tac; the visual
// estimate is T_vis. The object-frame offset M = T_tac⁻¹ · T_vis is stored at matching time, and
// raw points are corrected by p' = T_tac,k · M · T_tac,k⁻¹ · p, which follows the auxiliary
// filter's current estimate T_tac,k while tracking; at matching time this is T_vis · T_tac⁻¹ · p.
#include <vector>

#include "vtloc/geometry/pose.h"

namespace vtloc::mupf {

class MismatchCorrection {
 public:
  MismatchCorrection() = default;
  /// Store the mismatch between where touch (T_tac) and vision (T_vis) place the object.
  MismatchCorrection(const geometry::Pose& tactile_estimate, const geometry::Pose& visual_estimate);

  bool known() const { return known_; }
  void clear() { known_ = false; }
  /// Object-frame offset M = T_tac⁻¹ · T_vis.
  const geometry::Pose& offset() const { return offset_; }
  /// Root-frame correction T_tac,k · M · T_tac,k⁻¹ for the current auxiliary estimate.
  geometry::Pose correction(const geometry::Pose& tactile_estimate_now) const;
  /// Corrected copies of raw contact points (unchanged if no mismatch is known).
  std::vector<geometry::Vector3> correct(const std::vector<geometry::Vector3>& raw,
                                         const geometry::Pose& tactile_estimate_now) const;

 private:
  geometry::Pose offset_;
  bool known_ = false;
};

}  // namespace vtloc::mupf
