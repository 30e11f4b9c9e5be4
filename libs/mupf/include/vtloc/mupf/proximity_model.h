#pragma once
// The proximity (closest-point) measurement model of Petrovskaya & Khatib used by the MUPF:
// hᵢ(x) = x ∘ closest(x⁻¹ ∘ pᵢ), the surface point nearest to each measured point pᵢ at pose x.
// Per-point likelihood: Gaussian with σ, optionally mixed with a uniform outlier density
// (heavy-tailed), so one stray point cannot dominate a step.
#include <functional>
#include <memory>
#include <vector>

#include "vtloc/geometry/grid_backend.h"
#include "vtloc/geometry/nearest_point.h"
#include "vtloc/geometry/ray_caster.h"
#include "vtloc/mupf/measurement_model.h"

namespace vtloc::mupf {

/// Optional free-space (visibility) term for visual points: the segment from each measured point
/// to the camera is free space, so a probe `offset` metres along it must lie outside the object
/// and see the camera. A hypothesis that places object material there (e.g. the box flipped so
/// that the observed face becomes its far side) loses −½ (depth/σ)² per violating point (depth
/// capped at 3σ). Used in the weights only, not in the UKF update. Two ways to tell (object
/// frame; make_free_space in free_space.h picks one for a mesh):
/// - `signed_distance` (negative inside): depth = −s at the probe. Needs a closed mesh.
/// - `rays` and `distance` (unsigned): when the probe's way to the camera crosses the surface,
///   depth = min(distance to that first crossing, distance of the probe to the surface), else 0.
///   No inside/outside needed: works for open meshes (scans with holes). The min keeps a probe
///   just behind a face seen at a grazing angle as cheap as with the signed rule.
struct FreeSpace {
  std::function<double(const geometry::Vector3&)> signed_distance;  // object frame
  std::shared_ptr<const geometry::RayCaster> rays;                  // used without signed_distance
  std::function<double(const geometry::Vector3&)> distance;         // unsigned, with rays
  geometry::Vector3 viewpoint = geometry::Vector3::Zero();          // camera, root frame
  double offset = 0.02;                                             // m along the ray
  explicit operator bool() const { return signed_distance || rays; }
};

struct ProximityNoise {
  double sigma = 0.005;              // m, per coordinate
  double outlier_probability = 0.0;  // ε of the mixture (1−ε) N(r; σ²I) + ε ρ; 0 = pure Gaussian
  double outlier_density = 1.0;      // ρ, per m³ (uniform outliers over about a cubic metre)
  double robust_update_scale = 0.0;  // > 0: in the UKF update, points with |r| > c·s get their
                                     // variance scaled by (|r|/(c·s))², s = max(σ, median |r|)
};

class ProximityModel final : public MeasurementModel {
 public:
  ProximityModel(std::shared_ptr<const geometry::NearestPointBackend> backend,
                 std::vector<geometry::Vector3> points, ProximityNoise noise,
                 FreeSpace free_space = {});

  Eigen::Index size() const override { return y_.size(); }
  const Eigen::VectorXd& measurement() const override { return y_; }
  void predict(const geometry::Pose& x, Eigen::Ref<Eigen::VectorXd> out) const override;
  /// Point-major: all poses of one point, then the next point (same values as predict()).
  void predict_batch(std::span<const geometry::Pose> poses,
                     Eigen::Ref<Eigen::MatrixXd> out) const override;
  void update_variances(const Eigen::VectorXd& residual_at_mean,
                        Eigen::Ref<Eigen::VectorXd> out) const override;
  double log_likelihood(const Eigen::VectorXd& residual) const override;
  double log_likelihood_at(const geometry::Pose& x) const override;

  /// Log-likelihood from per-point squared distances (the same kernel as log_likelihood).
  double log_likelihood_from_squared(const double* squared_distances, std::size_t count) const;
  /// Mean point-to-surface distance at pose x (the thesis's performance index).
  double mean_distance(const geometry::Pose& x) const;

  const std::vector<geometry::Vector3>& points() const { return points_; }
  const ProximityNoise& noise() const { return noise_; }

 private:
  std::shared_ptr<const geometry::NearestPointBackend> backend_;
  // Set when backend_ is a grid: predictions then go through its fused pose kernel
  // (GridBackend::closest_from_poses), in predict() and predict_batch() alike.
  const geometry::GridBackend* grid_ = nullptr;
  std::vector<geometry::Vector3> points_;
  Eigen::VectorXd y_;
  ProximityNoise noise_;
  double log_inlier_norm_ = 0.0;  // log (1−ε)(2πσ²)^(−3/2)
  double log_outlier_ = 0.0;      // log ε ρ
  FreeSpace free_space_;
  std::vector<geometry::Vector3> probes_;  // root-frame free-space probes, one per point
};

}  // namespace vtloc::mupf
