# End-to-end runs of vtloc-experiment (one short trial per scenario, seed 3) against the accuracy
# measured for that seed with a margin.
# The tool is defined later (tools/ is added after tests/), so it is referenced by generator
# expression, which is resolved at generate time.
if(NOT VTLOC_BUILD_TOOLS)
  return()
endif()
find_package(GTest REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
add_executable(test_sim_experiment experiment_test.cpp)
target_link_libraries(test_sim_experiment PRIVATE GTest::gtest
  nlohmann_json::nlohmann_json Threads::Threads)
set_target_properties(test_sim_experiment PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests)
add_test(NAME sim.experiment COMMAND test_sim_experiment $<TARGET_FILE:vtloc-experiment>
  WORKING_DIRECTORY ${CMAKE_BINARY_DIR})
# Release: 415 s alone on the shared 2-core machine, over 900 s beside the accuracy tests
# under ctest -j2 there (2026-12-17); the limit only stops a hung run.
math(EXPR timeout "1800 * ${VTLOC_TEST_TIMEOUT_SCALE}")
set_tests_properties(sim.experiment PROPERTIES LABELS integration TIMEOUT ${timeout})
