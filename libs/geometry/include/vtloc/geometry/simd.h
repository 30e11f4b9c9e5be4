#pragma once
// The instruction set of vtloc's hand-vectorised kernels (the grid pose kernel, the UKF's
// moments). Every level performs the same IEEE operations in the same order (no FMA), so the
// level changes speed only, never a result (tests check that; the kernels are compiled without
// FMA contraction, so even on another architecture they round alike, though Eigen and libm
// elsewhere in the program may not). The active level starts at the best one this build and CPU
// support and can be lowered for benchmarks and tests.
namespace vtloc::geometry {

enum class SimdLevel {
  portable,  // plain C++, one lane at a time: every CPU (ARM, ...); the reference of the others
  sse2,      // 128-bit registers: every x86-64 CPU
  avx2,      // 256-bit registers: x86-64 CPUs with AVX2 (Haswell, Zen and later)
};

/// True when this build has the level's kernels and the CPU can run them.
bool simd_level_available(SimdLevel level);
/// The level the kernels use now.
SimdLevel simd_level();
/// Process-wide; throws std::invalid_argument for an unavailable level. Safe to call while
/// kernels run (a kernel reads the level once per call).
void set_simd_level(SimdLevel level);
const char* simd_level_name(SimdLevel level);

}  // namespace vtloc::geometry
