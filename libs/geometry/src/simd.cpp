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

std::atomic<SimdLevel>& active() {
  static std::atomic<SimdLevel> level{cpu_has_avx2() ? SimdLevel::avx2 : SimdLevel::sse2};
  return level;
}

}  // namespace

bool simd_level_available(SimdLevel level) {
  static const bool avx2 = cpu_has_avx2();
  return level == SimdLevel::sse2 || (level == SimdLevel::avx2 && avx2);
}

SimdLevel simd_level() { return active().load(std::memory_order_relaxed); }

void set_simd_level(SimdLevel level) {
  if (!simd_level_available(level))
    throw std::invalid_argument(std::string("SIMD level ") + simd_level_name(level) +
                                ": this CPU or build cannot run it");
  active().store(level, std::memory_order_relaxed);
}

const char* simd_level_name(SimdLevel level) { return level == SimdLevel::avx2 ? "avx2" : "sse2"; }

}  // namespace vtloc::geometry
