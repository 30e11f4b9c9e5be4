# libFuzzer targets of the configuration layer (only with -DVTLOC_FUZZ=ON and clang; run them
# with scripts/fuzz, which also instruments the libraries with -fsanitize=fuzzer-no-link).
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "fuzz/config: libFuzzer needs clang (CXX=clang++)")
endif()
add_executable(fuzz_ini fuzz_ini.cpp)
target_link_libraries(fuzz_ini PRIVATE vtloc_ports)
target_compile_options(fuzz_ini PRIVATE -fsanitize=fuzzer,address,undefined)
target_link_options(fuzz_ini PRIVATE -fsanitize=fuzzer,address,undefined)
