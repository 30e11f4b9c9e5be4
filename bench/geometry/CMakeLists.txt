# vtloc-geometry-bench: cost of one nearest-point lookup, exact vs grid, for 12 / ~5.5k / ~75k
# faces (Google Benchmark; meshes from <build>/data/meshes or VTLOC_DATA_DIR).
find_package(benchmark REQUIRED)
add_executable(vtloc-geometry-bench geometry_bench.cpp)
target_link_libraries(vtloc-geometry-bench PRIVATE vtloc_geometry benchmark::benchmark)
target_compile_definitions(vtloc-geometry-bench PRIVATE
  VTLOC_DEFAULT_DATA_DIR="${CMAKE_BINARY_DIR}/data")
