# vtloc-experiment: thesis experiments in the simulated world (needs libs/sim and libs/mupf).
# Debian's VTK config references MPI::MPI_C, so MPI is looked up first.
if(NOT TARGET vtloc_mupf OR NOT TARGET vtloc_sim)
  message(FATAL_ERROR "vtloc-experiment needs vtloc_mupf and vtloc_sim")
endif()
find_package(MPI COMPONENTS C QUIET)
find_package(VTK COMPONENTS ChartsCore ViewsContext2D RenderingContextOpenGL2 RenderingOpenGL2
  RenderingFreeType InteractionStyle IOImage CommonDataModel)
if(NOT VTK_FOUND)  # sim.experiment needs the tool: fail the configure instead of skipping it
  message(FATAL_ERROR "VTK not found: vtloc-experiment needs it (run scripts/install-deps)")
endif()
file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(vtloc-experiment ${sources})
target_link_libraries(vtloc-experiment PRIVATE vtloc_ports vtloc_robot vtloc_control vtloc_sim vtloc_groundtruth vtloc_mupf vtloc_geometry vtloc_render
  nlohmann_json::nlohmann_json ${VTK_LIBRARIES})
vtk_module_autoinit(TARGETS vtloc-experiment MODULES ${VTK_LIBRARIES})
