# Small helpers shared by every CMakeLists.txt of the project.

# add_subdirectory() for every direct child of DIR that has a CMakeLists.txt, in sorted order,
# except those whose name matches one of the EXCLUDE regular expressions (whole name).
function(vtloc_add_child_dirs dir)
  cmake_parse_arguments(ARG "" "" "EXCLUDE" ${ARGN})
  file(GLOB children LIST_DIRECTORIES true RELATIVE ${CMAKE_SOURCE_DIR}/${dir} ${CMAKE_SOURCE_DIR}/${dir}/*)
  list(SORT children)
  foreach(child IN LISTS children)
    set(excluded FALSE)
    foreach(pattern IN LISTS ARG_EXCLUDE)
      if(child MATCHES "^(${pattern})$")
        set(excluded TRUE)
      endif()
    endforeach()
    if(excluded)
      continue()
    endif()
    if(EXISTS ${CMAKE_SOURCE_DIR}/${dir}/${child}/CMakeLists.txt)
      add_subdirectory(${dir}/${child})
    endif()
  endforeach()
endfunction()

# vtloc_add_library(NAME DIR <dir> [DEPS ...]): a static library from DIR/src/*.cpp with public
# headers in DIR/include. Sources are globbed so that new files need no CMake edits.
function(vtloc_add_library name)
  cmake_parse_arguments(ARG "" "DIR" "DEPS;PRIVATE_DEPS" ${ARGN})
  file(GLOB_RECURSE sources CONFIGURE_DEPENDS ${ARG_DIR}/src/*.cpp ${ARG_DIR}/src/*.c)
  if(sources)
    add_library(${name} STATIC ${sources})
    target_include_directories(${name} PUBLIC ${ARG_DIR}/include PRIVATE ${ARG_DIR}/src)
    target_link_libraries(${name} PUBLIC ${ARG_DEPS} PRIVATE ${ARG_PRIVATE_DEPS})
  else()
    add_library(${name} INTERFACE)
    target_include_directories(${name} INTERFACE ${ARG_DIR}/include)
    target_link_libraries(${name} INTERFACE ${ARG_DEPS})
  endif()
endfunction()

# vtloc_add_gtests(LABEL <label> LIBS ...): one GoogleTest executable per *_test.cpp in the
# current source dir, registered with ctest under the given label (unit, integration, accuracy).
# TIMEOUT (s, default 600) is for Release and is multiplied by VTLOC_TEST_TIMEOUT_SCALE.
function(vtloc_add_gtests)
  cmake_parse_arguments(ARG "" "LABEL;TIMEOUT" "LIBS" ${ARGN})
  find_package(GTest REQUIRED)
  if(NOT ARG_TIMEOUT)
    set(ARG_TIMEOUT 600)
  endif()
  math(EXPR ARG_TIMEOUT "${ARG_TIMEOUT} * ${VTLOC_TEST_TIMEOUT_SCALE}")
  file(GLOB tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
  foreach(test_source IN LISTS tests)
    get_filename_component(stem ${test_source} NAME_WE)
    get_filename_component(dir_name ${CMAKE_CURRENT_SOURCE_DIR} NAME)
    set(target test_${dir_name}_${stem})
    add_executable(${target} ${test_source})
    target_link_libraries(${target} PRIVATE ${ARG_LIBS} GTest::gtest GTest::gtest_main Threads::Threads)
    set_target_properties(${target} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests)
    add_test(NAME ${dir_name}.${stem} COMMAND ${target} WORKING_DIRECTORY ${CMAKE_BINARY_DIR})
    set_tests_properties(${dir_name}.${stem} PROPERTIES LABELS ${ARG_LABEL} TIMEOUT ${ARG_TIMEOUT}
      ENVIRONMENT "VTLOC_SOURCE_DIR=${CMAKE_SOURCE_DIR};VTLOC_BUILD_DIR=${CMAKE_BINARY_DIR};VTLOC_DATA_DIR=${CMAKE_BINARY_DIR}/data;VTLOC_CACHE_DIR=${CMAKE_BINARY_DIR}/test-cache;VTLOC_TEST_TIMEOUT_SCALE=${VTLOC_TEST_TIMEOUT_SCALE}")
  endforeach()
endfunction()

# vtloc_simd_sources(<target> <baseline.cpp> <avx2.cpp>): a kernel with a baseline (SSE2 /
# portable) and an AVX2 translation unit. The AVX2 one gets -mavx2 and is chosen at run time
# (vtloc/geometry/simd.h); it shares no inline code with the rest of the program. Neither may
# contract a*b+c into an FMA: both must perform the same IEEE operations and give the same bits
# whatever flags the user adds. VTLOC_SIMD_AVX2 tells the target's sources that the AVX2 unit
# is built (x86-64 only).
function(vtloc_simd_sources target baseline avx2)
  set_source_files_properties(${baseline} TARGET_DIRECTORY ${target} PROPERTIES
    COMPILE_OPTIONS "-ffp-contract=off")
  if(CMAKE_SYSTEM_PROCESSOR MATCHES "^(x86_64|AMD64|amd64)$")
    set_source_files_properties(${avx2} TARGET_DIRECTORY ${target} PROPERTIES
      COMPILE_OPTIONS "-mavx2;-mno-fma;-ffp-contract=off")
    target_compile_definitions(${target} PRIVATE VTLOC_SIMD_AVX2)
  endif()
endfunction()
