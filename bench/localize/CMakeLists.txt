# vtloc-localize-bench: whole global localisations (the tools' and the localizer's assembly) on
# the accuracy test's meshes and clouds: success, errors, time and where the time goes.
find_package(TBB REQUIRED)
add_executable(vtloc-localize-bench localize_bench.cpp)
# The clouds are the accuracy test's scenario (tests/accuracy/scenario.h), so the bench and the
# test measure the same trials.
target_include_directories(vtloc-localize-bench PRIVATE ${PROJECT_SOURCE_DIR}/tests/accuracy ${PROJECT_SOURCE_DIR}/tools/common)
target_link_libraries(vtloc-localize-bench PRIVATE vtloc_mupf vtloc_geometry nlohmann_json::nlohmann_json TBB::tbb)
