# vtloc-run: a yarprun-compatible node server (`yarp run --on /NODE ...` and yarpmanager's
# <node> start, stop and watch modules through it); the protocol in libs/ports run_protocol.h.
file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(vtloc-run ${sources})
target_link_libraries(vtloc-run PRIVATE vtloc_ports Threads::Threads)
