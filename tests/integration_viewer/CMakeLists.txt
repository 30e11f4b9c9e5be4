# vtloc-viewer as a process (vtloc-server and the viewer on loopback, private YARP_CONFIG_HOME,
# a private Xvfb when DISPLAY is unset): poses, a cloud and contacts sent through ports, the
# snapshot PNG decoded with VTK's reader and checked against the camera's projection.
find_package(MPI COMPONENTS C QUIET)
find_package(VTK COMPONENTS IOImage CommonCore CommonDataModel)
if(NOT VTK_FOUND)
  message(FATAL_ERROR "VTK not found: the viewer tests need it (run scripts/install-deps)")
endif()
vtloc_add_gtests(LABEL integration LIBS vtloc_robot vtloc_control vtloc_ports vtloc_geometry
  nlohmann_json::nlohmann_json
  ${VTK_LIBRARIES} TIMEOUT 120)
