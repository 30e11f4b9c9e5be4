# libs/geometry: poses, meshes, nearest-point backends, sampling, ray casting, metrics.
# CGAL and assimp stay private (only a few .cpp files include them) so dependants compile fast.
# GLOBAL makes the imported targets visible to every dependant's link line (static library).
find_package(CGAL REQUIRED GLOBAL)
find_package(assimp REQUIRED GLOBAL)
find_package(TBB REQUIRED GLOBAL)

# The CGAL translation units are compiled apart: CGAL's usage requirements (-frounding-math)
# would otherwise slow down the hot loops of every other file of the library.
add_library(vtloc_geometry_cgal OBJECT cgal/cgal_mesh_tree.cpp cgal/cgal_self_intersection.cpp)
target_include_directories(vtloc_geometry_cgal PRIVATE include src)
target_link_libraries(vtloc_geometry_cgal PRIVATE Eigen3::Eigen CGAL::CGAL)

vtloc_add_library(vtloc_geometry DIR ${CMAKE_CURRENT_SOURCE_DIR}
  DEPS Eigen3::Eigen
  PRIVATE_DEPS vtloc_geometry_cgal assimp::assimp TBB::tbb Threads::Threads)

# The grid pose kernel: an SSE2 and an AVX2 translation unit (see cmake/VtlocSimd.cmake).
vtloc_simd_sources(vtloc_geometry src/grid_kernel_sse2.cpp src/grid_kernel_avx2.cpp)
