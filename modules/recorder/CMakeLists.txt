# vtloc-recorder: records ports into folders in YARP's dataset format (yarpdatadumper's), the
# format itself in libs/dataset.
file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(vtloc-recorder ${sources})
target_link_libraries(vtloc-recorder PRIVATE vtloc_dataset vtloc_ports Threads::Threads)
