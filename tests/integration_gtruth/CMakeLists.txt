# vtloc-gtruth end to end: synthetic images written by the tool, poses estimated by the tool.
find_package(nlohmann_json REQUIRED)
vtloc_add_gtests(LABEL integration LIBS vtloc_geometry nlohmann_json::nlohmann_json TIMEOUT 300)
