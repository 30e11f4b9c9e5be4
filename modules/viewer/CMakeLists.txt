# vtloc-viewer: the off-screen VTK viewer daemon (RFModule) for estimates, ground truth, clouds
# and contacts. It reads clouds and contacts exactly as vtloc-localizer does, so it compiles the
# localizer's message decoders (point_messages.cpp) instead of repeating them.
# Debian's VTK config references MPI::MPI_C, so MPI is looked up first.
find_package(MPI COMPONENTS C QUIET)
find_package(VTK COMPONENTS RenderingOpenGL2 RenderingCore RenderingFreeType FiltersCore
  FiltersSources IOImage CommonCore CommonDataModel)
if(NOT VTK_FOUND)  # a missing viewer (and its tests) must fail the configure, not skip them
  message(FATAL_ERROR "VTK not found: vtloc-viewer needs it (run scripts/install-deps)")
endif()
file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(vtloc-viewer ${sources} ${CMAKE_SOURCE_DIR}/modules/localizer/point_messages.cpp)
target_include_directories(vtloc-viewer PRIVATE ${CMAKE_SOURCE_DIR}/modules/localizer)
target_link_libraries(vtloc-viewer PRIVATE vtloc_robot vtloc_control vtloc_ports vtloc_geometry
  vtloc_render
  ${VTK_LIBRARIES} Threads::Threads)
vtk_module_autoinit(TARGETS vtloc-viewer MODULES ${VTK_LIBRARIES})
