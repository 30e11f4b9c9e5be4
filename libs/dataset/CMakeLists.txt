# libs/dataset: YARP's dataset format (what yarpdatadumper writes and yarpdataplayer reads: one
# folder per port with info.log and data.log) and the replay schedule, shared by vtloc-recorder,
# vtloc-player and the tests. Its own library rather than part of libs/ports, as YARP keeps
# libYARP_dataplayer beside libYARP_os: it uses Bottle and Stamp but no transport, and the port
# layer stays free of files it does not need.
vtloc_add_library(vtloc_dataset DIR ${CMAKE_CURRENT_SOURCE_DIR} DEPS vtloc_ports)
