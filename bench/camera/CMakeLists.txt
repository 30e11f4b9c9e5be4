# vtloc-camera-bench: the simulator's camera images (colour + registered depth, 640 x 480) and
# the ground-truth tracker's per-image work (board detection and pose) on such an image.
find_package(benchmark REQUIRED)
add_executable(vtloc-camera-bench camera_bench.cpp)
target_link_libraries(vtloc-camera-bench PRIVATE vtloc_sim vtloc_groundtruth benchmark::benchmark
  TBB::tbb)
# The mj_ray baseline reaches the world's internals.
find_package(mujoco REQUIRED)
target_include_directories(vtloc-camera-bench PRIVATE ${PROJECT_SOURCE_DIR}/libs/sim/src)
target_link_libraries(vtloc-camera-bench PRIVATE mujoco::mujoco)
