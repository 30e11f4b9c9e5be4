cmake_minimum_required(VERSION 3.25)
project(vtloc VERSION 0.1.0 LANGUAGES C CXX)

# vtloc: visuo-tactile object localisation (memory unscented particle filter) and its tools.
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)

option(VTLOC_WERROR "Treat warnings as errors" ON)
option(VTLOC_SANITIZE "Build with AddressSanitizer + UndefinedBehaviorSanitizer" OFF)
option(VTLOC_BUILD_TOOLS "Build command-line tools and benchmarks" ON)
option(VTLOC_FUZZ "Build libFuzzer targets (needs clang)" OFF)

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  # Paths relative to the source tree and no working directory in the hash (also with -g): a
  # clone in another folder (CI's) reuses what a build of the same sources already compiled.
  set(ccache_launcher ${CMAKE_COMMAND} -E env CCACHE_BASEDIR=${CMAKE_SOURCE_DIR}
      CCACHE_NOHASHDIR=true ${CCACHE_PROGRAM})
  set(CMAKE_C_COMPILER_LAUNCHER ${ccache_launcher})
  set(CMAKE_CXX_COMPILER_LAUNCHER ${ccache_launcher})
endif()

add_compile_options(-Wall -Wextra)
if(VTLOC_WERROR)
  add_compile_options(-Werror)
endif()
# Test time limits are stated for Release; instrumented code runs several times slower.
set(VTLOC_TEST_TIMEOUT_SCALE 1)
if(VTLOC_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
  set(VTLOC_TEST_TIMEOUT_SCALE 4)
endif()

list(APPEND CMAKE_MODULE_PATH ${CMAKE_SOURCE_DIR}/cmake)
include(VtlocHelpers)

find_package(Threads REQUIRED)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(nlohmann_json 3 REQUIRED)

enable_testing()

# Test meshes from Debian's libcgal-demo (installed by scripts/test), extracted once per build tree
# into <build>/data/meshes. Nothing from that package is committed to the repository.
set(VTLOC_CGAL_DATA_ARCHIVE /usr/share/doc/libcgal-dev/data.tar.gz)
set(VTLOC_TEST_MESHES bunny00 elephant cow ChineseDragon-10kv armadillo fandisk mushroom sphere)
if(EXISTS ${VTLOC_CGAL_DATA_ARCHIVE} AND NOT EXISTS ${CMAKE_BINARY_DIR}/data/meshes/.extracted)
  set(patterns)
  foreach(mesh IN LISTS VTLOC_TEST_MESHES)
    list(APPEND patterns data/meshes/${mesh}.off)
  endforeach()
  file(ARCHIVE_EXTRACT INPUT ${VTLOC_CGAL_DATA_ARCHIVE} DESTINATION ${CMAKE_BINARY_DIR} PATTERNS ${patterns})
  file(TOUCH ${CMAKE_BINARY_DIR}/data/meshes/.extracted)
elseif(NOT EXISTS ${VTLOC_CGAL_DATA_ARCHIVE})
  # The unit tests are always built and several need these meshes: fail here, not in ctest.
  message(FATAL_ERROR "libcgal-demo is not installed (${VTLOC_CGAL_DATA_ARCHIVE}): the tests need its meshes (run scripts/install-deps)")
endif()

# The tests' grid cache (VTLOC_CACHE_DIR of every test) starts empty at each configure, so that
# no grid built by an older build algorithm is read back.
file(REMOVE_RECURSE ${CMAKE_BINARY_DIR}/test-cache)

# Libraries, in dependency order (see docs in README: ports, geometry, mupf, sim; render: the
# off-screen display for VTK).
add_subdirectory(libs/ports)
add_subdirectory(libs/dataset)
add_subdirectory(libs/geometry)
add_subdirectory(libs/mupf)
add_subdirectory(libs/control)
add_subdirectory(libs/settings)
add_subdirectory(libs/sim)
add_subdirectory(libs/robot)
add_subdirectory(libs/render)
add_subdirectory(libs/groundtruth)

# Tests, tools, benchmarks, modules and fuzz targets: every sub-folder with a CMakeLists.txt.
# tests/<lib> hold unit tests; tests/integration_* and tests/accuracy need the tools.
if(VTLOC_BUILD_TOOLS)
  vtloc_add_child_dirs(tests)
else()
  vtloc_add_child_dirs(tests EXCLUDE "integration_.*" accuracy)
endif()
if(VTLOC_BUILD_TOOLS)
  vtloc_add_child_dirs(tools)
  vtloc_add_child_dirs(bench)
  vtloc_add_child_dirs(modules)
endif()
if(VTLOC_FUZZ)
  vtloc_add_child_dirs(fuzz)
endif()
