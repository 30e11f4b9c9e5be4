#pragma once
// Pose-estimation error metrics for tests, tools and the simulator.
#include <span>
#include <string>
#include <vector>

#include "vtloc/geometry/nearest_point.h"

namespace vtloc::geometry {

/// |t_estimate - t_truth| (m).
double translation_error(const Pose& estimate, const Pose& truth);
/// Angle of R_truth^-1 R_estimate, in [0, pi] (rad).
double rotation_error(const Pose& estimate, const Pose& truth);

/// Rotations S of the object frame that leave the object unchanged (always contains identity);
/// poses (R, t) and (R S, t) are then indistinguishable.
using SymmetryGroup = std::vector<Eigen::Quaterniond>;
/// Identity and 180 degrees about x, y and z: the rotations of a box with distinct sides.
SymmetryGroup box_symmetries();
/// Identity and 180 degrees about z: the bottle preset's elliptic section.
SymmetryGroup bottle_symmetries();
/// The group of a preset name (box presets, bottle), identity only for anything else.
SymmetryGroup symmetries_for_object(const std::string& spec);

/// min over S of the angle between R_estimate and R_truth S.
double symmetric_rotation_error(const Pose& estimate, const Pose& truth,
                                std::span<const Eigen::Quaterniond> symmetries);

/// ADD: mean over model points p of |T_estimate p - T_truth p|.
double add_error(const Pose& estimate, const Pose& truth, std::span<const Vector3> model_points);
/// ADD-S: mean over p of min over q of |T_estimate p - T_truth q| (brute force, O(n^2)).
double adds_error(const Pose& estimate, const Pose& truth, std::span<const Vector3> model_points);

/// Performance index of the thesis: mean distance from the root-frame points, brought into the
/// object frame by `pose`, to the surface (0 for an empty set).
double performance_index(const NearestPointBackend& backend, const Pose& pose,
                         std::span<const Vector3> root_points);

}  // namespace vtloc::geometry
