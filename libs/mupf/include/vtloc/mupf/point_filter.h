#pragma once
// The MUPF for point measurements: the unscented particle filter with the proximity model for
// visual clouds and tactile contacts, and the measurement memory. Time and data come in as
// arguments (no clocks, files or ports).
#include <memory>
#include <vector>

#include "vtloc/geometry/nearest_point.h"
#include "vtloc/mupf/measurement_memory.h"
#include "vtloc/mupf/proximity_model.h"
#include "vtloc/mupf/unscented_particle_filter.h"

namespace vtloc::mupf {

struct PointStep {
  std::vector<geometry::Vector3> points;  // root frame; empty = prediction only
  Modality modality = Modality::visual;
  MotionInput input;     // known displacement since the last step, and Δt
  double sigma = 0.0;    // > 0 overrides the modality's σ for this step (annealing schedules)
  FreeSpace free_space;  // optional visibility term for visual points (see proximity_model.h)
};

class PointFilter {
 public:
  PointFilter(FilterConfig config, std::shared_ptr<const geometry::NearestPointBackend> backend);

  void initialise() {
    core_.initialise();
    memory_.clear();
  }
  void initialise(ParticleSet particles) {
    core_.initialise(std::move(particles));
    memory_.clear();
  }

  StepResult step(const PointStep& step);

  const geometry::Pose& map_estimate() const { return core_.map_estimate(); }
  const geometry::Pose& mean_estimate() const { return core_.mean_estimate(); }
  /// Mean point-to-surface distance of `points` at `pose` (the thesis's performance index).
  double performance_index(const std::vector<geometry::Vector3>& points,
                           const geometry::Pose& pose) const;

  UnscentedParticleFilter& core() { return core_; }
  const UnscentedParticleFilter& core() const { return core_; }
  const MeasurementMemory& memory() const { return memory_; }
  const std::shared_ptr<const geometry::NearestPointBackend>& backend() const { return backend_; }
  /// Proximity noise of a modality as configured (σ optionally overridden).
  ProximityNoise noise(Modality modality, double sigma_override = 0.0) const;

 private:
  std::shared_ptr<const geometry::NearestPointBackend> backend_;
  UnscentedParticleFilter core_;
  MeasurementMemory memory_;
};

}  // namespace vtloc::mupf
