# vtloc-bench: time of one MUPF step over particles, points, mesh size, backend and threads.
find_package(TBB REQUIRED)
add_executable(vtloc-bench main.cpp)
target_link_libraries(vtloc-bench PRIVATE vtloc_mupf vtloc_geometry nlohmann_json::nlohmann_json TBB::tbb)
