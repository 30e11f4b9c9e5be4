# libs/sim: the simulated world (MuJoCo) and its sensors (depth camera, thesis cloud, fingertip
# contacts); the control phases live in libs/control. MuJoCo stays private: public headers use
# Eigen and geometry.
find_package(mujoco REQUIRED)
vtloc_add_library(vtloc_sim DIR ${CMAKE_CURRENT_SOURCE_DIR} DEPS vtloc_geometry Eigen3::Eigen
  PRIVATE_DEPS mujoco::mujoco TBB::tbb)
