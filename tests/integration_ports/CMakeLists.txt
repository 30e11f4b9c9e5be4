# Multi-process tests: vtloc-server and vtloc processes on loopback, each test with its own
# YARP_CONFIG_HOME and an OS-chosen name-server port, so they can run in parallel.
vtloc_add_gtests(LABEL integration LIBS vtloc_ports nlohmann_json::nlohmann_json TIMEOUT 180)
