add_executable(vtloc-server main.cpp)
target_link_libraries(vtloc-server PRIVATE vtloc_ports nlohmann_json::nlohmann_json)
