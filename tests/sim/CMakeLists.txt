# Unit tests of libs/sim (physics sanity, sensor geometry, controller); slow ones are integration.
file(GLOB integration_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/integration/*_test.cpp)
vtloc_add_gtests(LABEL unit LIBS vtloc_sim vtloc_robot vtloc_control TBB::tbb TIMEOUT 120)
if(integration_sources)
  add_subdirectory(integration)
endif()
# The slab test checks the MJCF builder's internal convex decomposition.
target_include_directories(test_sim_collision_slabs_test PRIVATE ${PROJECT_SOURCE_DIR}/libs/sim/src)
# The ray caster's test compares it with MuJoCo's mj_ray through the library's internals.
target_include_directories(test_sim_scene_rays_test PRIVATE ${PROJECT_SOURCE_DIR}/libs/sim/src)
find_package(mujoco REQUIRED)
target_link_libraries(test_sim_scene_rays_test PRIVATE mujoco::mujoco)
