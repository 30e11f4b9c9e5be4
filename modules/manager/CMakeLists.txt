# vtloc-manager: runs a yarpmanager application file (modules here, and on yarprun nodes).
file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(vtloc-manager ${sources})
target_link_libraries(vtloc-manager PRIVATE vtloc_ports nlohmann_json::nlohmann_json Threads::Threads)
