# libFuzzer targets of the transport layer (only with -DVTLOC_FUZZ=ON and clang; scripts/fuzz
# builds and runs them). fuzz_bottle: Bottle/Vector/PointCloud decoders, binary and text;
# fuzz_handshake: carrier magic, sender name, index, port command, ack, name-server lines.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(WARNING "fuzz/ports: libFuzzer needs clang (CXX=clang++); fuzz_bottle/fuzz_handshake not built")
  return()
endif()
foreach(target fuzz_bottle fuzz_handshake)
  add_executable(${target} ${target}.cpp)
  target_link_libraries(${target} PRIVATE vtloc_ports)
  target_compile_options(${target} PRIVATE -fsanitize=fuzzer,address,undefined)
  target_link_options(${target} PRIVATE -fsanitize=fuzzer,address,undefined)
endforeach()
