#include "vtloc/geometry/simd.h"

#include <atomic>
#include <stdexcept>
#include <string>

namespace vtloc::geometry {
namespace {

bool cpu_has_avx2() {
#if defined(VTLOC_SIMD_AVX2) && (defined(__x86_64__) || defined(__i386__))
  return __builtin_cpu_supports("avx2");
#else
  return false;  // no AVX2 kernels in this build
#endif
}

constexpr bool kHasSse2 =
#if defined(__SSE2__)
    true;
#else
    false;
#endif

SimdLevel best_level() {
  if (cpu_has_avx2()) return SimdLevel::avx2;
  return kHasSse2 ? SimdLevel::sse2 : SimdLevel::portable;
}

std::atomic<SimdLevel>& active() {
  static std::atomic<SimdLevel> level{best_level()};
  return level;
}

}  // namespace

bool simd_level_available(SimdLevel level) {
  static const bool avx2 = cpu_has_avx2();
  switch (level) {
    case SimdLevel::portable:
      return true;
    case SimdLevel::sse2:
      return kHasSse2;
    case SimdLevel::avx2:
      return avx2;
  }
  return false;
}

SimdLevel simd_level() { return active().load(std::memory_order_relaxed); }

void set_simd_level(SimdLevel level) {
  if (!simd_level_available(level))
    throw std::invalid_argument(std::string("SIMD level ") + simd_level_name(level) +
                                ": this CPU or build cannot run it");
  active().store(level, std::memory_order_relaxed);
}

const char* simd_level_name(SimdLevel level) {
  switch (level) {
    case SimdLevel::portable:
      return "portable";
    case SimdLevel::sse2:
      return "sse2";
    case SimdLevel::avx2:
      return "avx2";
  }
  return "?";
}

}  // namespace vtloc::geometry
