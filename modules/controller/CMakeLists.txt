# vtloc-controller: the thesis's control module (home, localize, approach, push, pull, rotate,
# run) driving the robot through its ports and the localizer through its RPC.
file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(vtloc-controller ${sources})
target_link_libraries(vtloc-controller PRIVATE vtloc_robot vtloc_control vtloc_ports
  vtloc_geometry Threads::Threads)
