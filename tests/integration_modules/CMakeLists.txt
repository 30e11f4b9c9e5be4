# Module tests: vtloc-server, vtloc-localizer and vtloc-manager as processes on loopback, each
# test with its own YARP_CONFIG_HOME and an OS-chosen name-server port (parallel-safe).
vtloc_add_gtests(LABEL integration LIBS vtloc_ports vtloc_geometry nlohmann_json::nlohmann_json
  TIMEOUT 240)
