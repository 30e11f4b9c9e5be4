# libs/robot: the robot interface of libs/control implemented twice: by the simulated world
# (libs/sim) and as port messages (libs/ports Bottles), which a simulator or a real-robot bridge
# publishes and vtloc-controller reads.
vtloc_add_library(vtloc_robot DIR ${CMAKE_CURRENT_SOURCE_DIR}
  DEPS vtloc_control vtloc_sim vtloc_ports vtloc_geometry)
