# vtloc-recorder and vtloc-player as processes on loopback (each test with its own
# YARP_CONFIG_HOME and an OS-chosen name-server port): record, check the files line by line,
# replay with timing, speed, seek, pause, loop; bad lines skipped.
vtloc_add_gtests(LABEL integration LIBS vtloc_ports nlohmann_json::nlohmann_json TIMEOUT 300)
