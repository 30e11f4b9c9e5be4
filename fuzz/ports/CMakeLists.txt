# libFuzzer targets of the transport layer (only with -DVTLOC_FUZZ=ON and clang; scripts/fuzz
# builds and runs them). fuzz_bottle: Bottle/Vector/PointCloud decoders, binary and text;
# fuzz_handshake: carrier magic, sender name, index, port command, ack, name-server lines;
# fuzz_application: the yarpmanager application XML reader and the nesting of applications;
# fuzz_image: the image decoder (generic, RGB, mono and float readers, and the text form).
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "fuzz/ports: libFuzzer needs clang (CXX=clang++)")
endif()
foreach(target fuzz_bottle fuzz_handshake fuzz_application fuzz_image)
  add_executable(${target} ${target}.cpp)
  target_link_libraries(${target} PRIVATE vtloc_ports)
  target_compile_options(${target} PRIVATE -fsanitize=fuzzer,address,undefined)
  target_link_options(${target} PRIVATE -fsanitize=fuzzer,address,undefined)
endforeach()
