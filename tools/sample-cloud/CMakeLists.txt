# vtloc-sample-cloud: a visible-side noisy point cloud of an object at a known pose.
add_executable(vtloc-sample-cloud main.cpp)
target_link_libraries(vtloc-sample-cloud PRIVATE vtloc_geometry nlohmann_json::nlohmann_json)
