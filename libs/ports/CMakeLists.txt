# libs/ports: YARP-compatible transport (Bottle, carriers, name client, ports, RPC) and
# configuration/lifecycle (ResourceFinder, RFModule, application XML). Sources are globbed.
find_package(tinyxml2 REQUIRED)
find_package(OpenSSL REQUIRED)  # HMAC-SHA256 of YARP's port authentication
vtloc_add_library(vtloc_ports DIR ${CMAKE_CURRENT_SOURCE_DIR} DEPS Threads::Threads tinyxml2::tinyxml2
  PRIVATE_DEPS OpenSSL::Crypto)
# The project's conf/ is the last configuration root (ResourceFinder): an absolute path.
set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/src/resource_finder_paths.cpp PROPERTIES
  COMPILE_DEFINITIONS "VTLOC_PROJECT_CONF_DIR=\"${PROJECT_SOURCE_DIR}/conf\"")
