# libs/mupf: the memory unscented particle filter (see include/vtloc/mupf/*.h).
# Knows nothing of files, ports or clocks: data and time come in as arguments.
find_package(TBB REQUIRED GLOBAL)
vtloc_add_library(vtloc_mupf DIR ${CMAKE_CURRENT_SOURCE_DIR}
  DEPS vtloc_geometry Eigen3::Eigen TBB::tbb)
