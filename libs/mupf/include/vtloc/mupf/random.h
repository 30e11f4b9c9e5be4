#pragma once
// Explicitly seeded random streams. Every particle slot of every step draws from its own stream,
// derived from (seed, step, slot) by splitmix64 mixing, so results do not depend on how the
// particles are scheduled over threads.
#include <cstdint>

#include "vtloc/geometry/pose.h"

namespace vtloc::mupf {

/// One splitmix64 output for the given state (a good 64-bit mixer).
std::uint64_t splitmix64(std::uint64_t x);

/// Seed of the stream for (seed, step, slot); distinct inputs give unrelated streams.
std::uint64_t stream_seed(std::uint64_t seed, std::uint64_t step, std::uint64_t slot);

/// xoshiro256** generator with uniform and standard-normal draws (Box-Muller, no cached state
/// shared between streams).
class Rng {
 public:
  explicit Rng(std::uint64_t seed);
  std::uint64_t next();
  /// Uniform in [0, 1).
  double uniform();
  /// Uniform in [a, b).
  double uniform(double a, double b) { return a + (b - a) * uniform(); }
  double normal();
  geometry::Vector6 normal6();
  geometry::Vector3 normal3();

 private:
  std::uint64_t s_[4];
  double spare_ = 0.0;
  bool has_spare_ = false;
};

}  // namespace vtloc::mupf
