#pragma once
// The thesis's simulated point cloud: points sampled on the object faces that face an observer
// (back-face culling, no occlusion test unless asked), Gaussian noise, every 0.5 s.
// Differences from the original: uniform area-weighted sampling instead of Poisson-disk, and an
// optional occlusion test by ray casting.
#include <cstdint>
#include <random>

#include "vtloc/sim/world.h"

namespace vtloc::sim {

struct ThesisCloudConfig {
  /// Observer in the root frame. The thesis's (0, 0.07, 0.93) m in the world is (0, -0.07, 0.33)
  /// in the root frame of the turned robot.
  Vector3 observer{0.0, -0.07, 0.33};
  int points = 100;
  double noise_sigma = 0.0055;  // per coordinate (m)
  double period = 0.5;          // s of simulated time between clouds
  /// Drop samples hidden from the observer by another body (the hand); the thesis did not.
  bool occlusion_test = false;
};

class ThesisCloud {
 public:
  ThesisCloud(ThesisCloudConfig config, std::uint64_t seed);
  /// One cloud of the object at its current ground-truth pose.
  PointCloud sample(const World& world);
  /// A cloud if `period` has elapsed since the last one (the first call always samples).
  bool poll(const World& world, PointCloud& out);
  const ThesisCloudConfig& config() const { return config_; }

 private:
  ThesisCloudConfig config_;
  std::mt19937_64 rng_;
  double last_time_ = -1.0;
};

}  // namespace vtloc::sim
