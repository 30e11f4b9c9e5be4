# vtloc-player: replays dataset folders (vtloc-recorder's or yarpdatadumper's) with their
# recorded timing; the format and the schedule in libs/dataset.
file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(vtloc-player ${sources})
target_link_libraries(vtloc-player PRIVATE vtloc_dataset vtloc_ports Threads::Threads)
