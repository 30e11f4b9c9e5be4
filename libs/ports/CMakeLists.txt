# libs/ports: YARP-compatible transport (Bottle, carriers, name client, ports, RPC) and
# configuration/lifecycle (ResourceFinder, RFModule, application XML). Sources are globbed.
find_package(tinyxml2 REQUIRED)
vtloc_add_library(vtloc_ports DIR ${CMAKE_CURRENT_SOURCE_DIR} DEPS Threads::Threads tinyxml2::tinyxml2)
