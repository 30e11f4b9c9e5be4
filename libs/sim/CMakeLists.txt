# libs/sim: the simulated world (MuJoCo), its sensors (depth camera, thesis cloud, fingertip
# contacts) and the hand controller. MuJoCo stays private: public headers use Eigen and geometry.
find_package(mujoco REQUIRED)
vtloc_add_library(vtloc_sim DIR ${CMAKE_CURRENT_SOURCE_DIR} DEPS vtloc_geometry Eigen3::Eigen
  PRIVATE_DEPS mujoco::mujoco)
