# vtloc-localizer: the filter daemon (RFModule) around vtloc::mupf, with YARP-compatible ports.
find_package(TBB REQUIRED)
file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(vtloc-localizer ${sources})
target_link_libraries(vtloc-localizer PRIVATE vtloc_settings vtloc_ports vtloc_mupf vtloc_geometry
  nlohmann_json::nlohmann_json TBB::tbb)
