# End-to-end tests of the command-line tools and the simulator daemon, run as a user runs them
# (binaries from <build>/bin, outputs parsed and checked against the geometry library).
find_package(nlohmann_json REQUIRED)
vtloc_add_gtests(LABEL integration
  LIBS vtloc_geometry vtloc_ports nlohmann_json::nlohmann_json TIMEOUT 600)
