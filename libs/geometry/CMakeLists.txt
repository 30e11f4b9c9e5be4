# libs/geometry: poses, meshes, nearest-point backends, sampling, ray casting, metrics.
# CGAL and assimp stay private (only a few .cpp files include them) so dependants compile fast.
# GLOBAL makes the imported targets visible to every dependant's link line (static library).
find_package(CGAL REQUIRED GLOBAL)
find_package(assimp REQUIRED GLOBAL)
find_package(TBB REQUIRED GLOBAL)

# The CGAL translation unit is compiled apart: CGAL's usage requirements (-frounding-math)
# would otherwise slow down the hot loops of every other file of the library.
add_library(vtloc_geometry_cgal OBJECT cgal/cgal_mesh_tree.cpp)
target_include_directories(vtloc_geometry_cgal PRIVATE include src)
target_link_libraries(vtloc_geometry_cgal PRIVATE Eigen3::Eigen CGAL::CGAL)

vtloc_add_library(vtloc_geometry DIR ${CMAKE_CURRENT_SOURCE_DIR}
  DEPS Eigen3::Eigen
  PRIVATE_DEPS vtloc_geometry_cgal assimp::assimp TBB::tbb Threads::Threads)

# The grid pose kernel's AVX2 variant is its own translation unit with -mavx2 (chosen at run
# time when the CPU has AVX2). Neither kernel variant may contract a*b+c into an FMA: both must
# perform the same IEEE operations, so that they give the same bits whatever the flags.
set_source_files_properties(src/grid_kernel_sse2.cpp PROPERTIES COMPILE_OPTIONS "-ffp-contract=off")
if(CMAKE_SYSTEM_PROCESSOR MATCHES "^(x86_64|AMD64|amd64)$")
  set_source_files_properties(src/grid_kernel_avx2.cpp PROPERTIES
    COMPILE_OPTIONS "-mavx2;-mno-fma;-ffp-contract=off")
  target_compile_definitions(vtloc_geometry PRIVATE VTLOC_GRID_KERNEL_AVX2)
endif()
