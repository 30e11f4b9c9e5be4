add_executable(vtloc main.cpp commands.cpp)
target_link_libraries(vtloc PRIVATE vtloc_ports nlohmann_json::nlohmann_json)
