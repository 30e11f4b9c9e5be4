add_executable(vtloc-port-bench port_bench.cpp)
target_link_libraries(vtloc-port-bench PRIVATE vtloc_ports nlohmann_json::nlohmann_json)
