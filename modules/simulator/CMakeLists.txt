# vtloc-simulator: the MuJoCo world of libs/sim (object, table, hand, sensors) behind
# YARP-compatible ports, stepped in simulated time; the robot behind its robot ports (libs/robot).
file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(vtloc-simulator ${sources})
target_link_libraries(vtloc-simulator PRIVATE vtloc_robot vtloc_control vtloc_ports vtloc_sim
  vtloc_groundtruth vtloc_geometry Threads::Threads)
