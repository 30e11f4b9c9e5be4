# vtloc_render: what off-screen VTK rendering needs around VTK itself (a display: the current
# DISPLAY or a private Xvfb). No VTK dependency; used by tools/experiment and modules/viewer.
vtloc_add_library(vtloc_render DIR ${CMAKE_CURRENT_SOURCE_DIR})
