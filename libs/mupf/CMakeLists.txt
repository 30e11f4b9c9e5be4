# libs/mupf: the memory unscented particle filter (see include/vtloc/mupf/*.h).
# Knows nothing of files, ports or clocks: data and time come in as arguments.
find_package(TBB REQUIRED GLOBAL)
vtloc_add_library(vtloc_mupf DIR ${CMAKE_CURRENT_SOURCE_DIR}
  DEPS vtloc_geometry Eigen3::Eigen TBB::tbb)
# The UKF moments kernel: an SSE2 and an AVX2 translation unit (cmake/VtlocHelpers.cmake).
vtloc_simd_sources(vtloc_mupf src/ukf_moments_sse2.cpp src/ukf_moments_avx2.cpp)
