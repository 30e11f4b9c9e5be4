# libs/geometry: poses, meshes, nearest-point backends, sampling, ray casting, metrics.
# CGAL and assimp stay private (only a few .cpp files include them) so dependants compile fast.
# GLOBAL makes the imported targets visible to every dependant's link line (static library).
find_package(CGAL REQUIRED GLOBAL)
find_package(assimp REQUIRED GLOBAL)
find_package(TBB REQUIRED GLOBAL)
vtloc_add_library(vtloc_geometry DIR ${CMAKE_CURRENT_SOURCE_DIR}
  DEPS Eigen3::Eigen
  PRIVATE_DEPS CGAL::CGAL assimp::assimp TBB::tbb Threads::Threads)
