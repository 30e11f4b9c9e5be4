# libFuzzer targets of the localizer daemon's input decoding (only with -DVTLOC_FUZZ=ON and clang;
# scripts/fuzz builds and runs them). fuzz_point_messages: cloud:i, contacts:i and velocity:i as
# the module decodes them. The module's own point_messages.cpp is compiled in (the daemon itself
# is only built with the tools); it needs the ports library and geometry's Eigen types only.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "fuzz/localizer: libFuzzer needs clang (CXX=clang++)")
endif()
add_executable(fuzz_point_messages fuzz_point_messages.cpp
  ${PROJECT_SOURCE_DIR}/modules/localizer/point_messages.cpp)
target_include_directories(fuzz_point_messages PRIVATE ${PROJECT_SOURCE_DIR}/modules/localizer
  $<TARGET_PROPERTY:vtloc_geometry,INTERFACE_INCLUDE_DIRECTORIES>)
target_link_libraries(fuzz_point_messages PRIVATE vtloc_ports Eigen3::Eigen)
target_compile_options(fuzz_point_messages PRIVATE -fsanitize=fuzzer,address,undefined)
target_link_options(fuzz_point_messages PRIVATE -fsanitize=fuzzer,address,undefined)
