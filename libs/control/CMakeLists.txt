# libs/control: the hand's control phases (approach, hook, minimum-jerk push, pull, rotate, home,
# closing fingers until contact) behind a small robot interface. Geometry only: no ports, no sim.
vtloc_add_library(vtloc_control DIR ${CMAKE_CURRENT_SOURCE_DIR} DEPS vtloc_geometry Eigen3::Eigen)
