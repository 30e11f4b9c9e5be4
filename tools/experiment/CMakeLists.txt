# vtloc-experiment: thesis experiments in the simulated world (needs libs/sim and libs/mupf).
# Debian's VTK config references MPI::MPI_C, so MPI is looked up first.
if(NOT TARGET vtloc_mupf OR NOT TARGET vtloc_sim)
  message(WARNING "vtloc-experiment needs vtloc_mupf and vtloc_sim: not built")
  return()
endif()
find_package(MPI COMPONENTS C QUIET)
find_package(VTK COMPONENTS ChartsCore ViewsContext2D RenderingContextOpenGL2 RenderingOpenGL2
  RenderingFreeType InteractionStyle IOImage CommonDataModel QUIET)
if(NOT VTK_FOUND)
  message(WARNING "VTK not found: vtloc-experiment is not built")
  return()
endif()
file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(vtloc-experiment ${sources})
target_link_libraries(vtloc-experiment PRIVATE vtloc_robot vtloc_control vtloc_sim vtloc_mupf vtloc_geometry vtloc_render
  nlohmann_json::nlohmann_json ${VTK_LIBRARIES})
vtk_module_autoinit(TARGETS vtloc-experiment MODULES ${VTK_LIBRARIES})
