# vtloc-localize: static localisation of an object from a point cloud and/or contact points.
find_package(TBB REQUIRED)
add_executable(vtloc-localize main.cpp)
target_link_libraries(vtloc-localize PRIVATE vtloc_settings vtloc_ports vtloc_mupf vtloc_geometry nlohmann_json::nlohmann_json TBB::tbb)
