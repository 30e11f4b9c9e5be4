#pragma once
// Tactile tracking with visuo-tactile mismatch correction (thesis §6.3, full rigid transform).
// The main filter tracks the object in the visual frame; an auxiliary filter, started as a copy
// of the main one, tracks it from the raw kinematic contact points. After matching, the offset
// between the two estimates corrects every raw contact set before it reaches the main filter.
#include <memory>

#include "vtloc/mupf/mismatch_correction.h"
#include "vtloc/mupf/point_filter.h"

namespace vtloc::mupf {

class VisuoTactileTracker {
 public:
  /// `main` must already be localised (e.g. visually); the auxiliary filter starts as its copy.
  VisuoTactileTracker(const PointFilter& main, const FilterConfig& aux_config);

  /// One matching cycle: raw contacts (object held still) step only the auxiliary filter.
  StepResult match(const std::vector<geometry::Vector3>& raw_contacts, const MotionInput& input);
  /// Ends matching: stores M = T_tac⁻¹ · T_vis from the auxiliary and the main estimates.
  void finish_matching();
  /// One tracking cycle: the auxiliary filter steps with the raw contacts, the main filter with
  /// the corrected ones (p' = T_tac · M · T_tac⁻¹ · p; the raw ones if no mismatch is known).
  StepResult track(const std::vector<geometry::Vector3>& raw_contacts, const MotionInput& input);

  PointFilter& main() { return main_; }
  PointFilter& auxiliary() { return aux_; }
  const MismatchCorrection& correction() const { return correction_; }

 private:
  PointFilter main_;
  PointFilter aux_;
  MismatchCorrection correction_;
};

}  // namespace vtloc::mupf
