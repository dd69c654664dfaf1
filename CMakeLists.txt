cmake_minimum_required(VERSION 3.20)
project(sphcast VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
# No -ffast-math: results must not depend on how the compiler reassociates sums.
set(CMAKE_CXX_FLAGS_RELEASE "-O3 -DNDEBUG")

option(SPHCAST_NATIVE "Optimise for this machine's CPU" ON)
if(SPHCAST_NATIVE AND CMAKE_BUILD_TYPE STREQUAL "Release")
  add_compile_options(-march=native)
endif()
add_compile_options(-Wall -Wextra)

# `make sanitize`: every target with AddressSanitizer and UBSan, any UB fatal so that a
# test fails on it; -O1 keeps the instrumented unit tests fast enough for CI.
option(SPHCAST_SANITIZE "Build with -fsanitize=address,undefined" OFF)
if(SPHCAST_SANITIZE)
  set(SPHCAST_SANITIZER_FLAGS -fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  # -g1 (line tables) is what the sanitizers' reports need. The gathers are not flattened
  # (SPHCAST_NO_FLATTEN): instrumented, each flattened scheme unit took a quarter of an hour
  # to compile, unflattened half a minute.
  add_compile_options(${SPHCAST_SANITIZER_FLAGS} -O1 -g1)
  add_compile_definitions(SPHCAST_NO_FLATTEN)
  add_link_options(${SPHCAST_SANITIZER_FLAGS})
endif()

find_package(OpenMP REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET cairo)
# gmsh (with OpenCASCADE) meshes CAD dies; Debian's libgmsh-dev ships no CMake package.
find_library(GMSH_LIB gmsh REQUIRED)
find_path(GMSH_INCLUDE_DIR gmsh.h REQUIRED)

# The layers, each its own library (docs/architecture.md). The solver core needs nothing but
# the standard library and OpenMP; CAD, DXF, YAML and cairo sit in the layers above it.
function(sphcast_layer name)
  cmake_parse_arguments(L "" "" "DIRS;LINKS" ${ARGN})
  set(sources)
  foreach(dir ${L_DIRS})
    file(GLOB dir_sources CONFIGURE_DEPENDS src/sphcast/${dir}/*.cpp)
    list(APPEND sources ${dir_sources})
  endforeach()
  add_library(${name} STATIC ${sources})
  target_include_directories(${name} PUBLIC src)
  target_link_libraries(${name} PUBLIC ${L_LINKS})
endfunction()

sphcast_layer(sphcast_core DIRS core neighbours exec physics integrate inlet solver LINKS OpenMP::OpenMP_CXX)
sphcast_layer(sphcast_analysis DIRS analysis LINKS sphcast_core)
sphcast_layer(sphcast_output DIRS output LINKS sphcast_analysis)
sphcast_layer(sphcast_pictures DIRS pictures LINKS sphcast_output PkgConfig::CAIRO)
sphcast_layer(sphcast_case DIRS case LINKS sphcast_core yaml-cpp)
find_library(DXFLIB dxflib REQUIRED)
find_path(DXFLIB_INCLUDE dl_dxf.h PATH_SUFFIXES dxflib REQUIRED)
sphcast_layer(sphcast_geometry DIRS geometry LINKS sphcast_core ${DXFLIB} ${GMSH_LIB})
target_include_directories(sphcast_geometry SYSTEM PRIVATE ${DXFLIB_INCLUDE})
target_include_directories(sphcast_geometry SYSTEM PUBLIC ${GMSH_INCLUDE_DIR})
sphcast_layer(sphcast_setup DIRS setup LINKS sphcast_case sphcast_geometry)
# Past one machine: the domain decomposition on Open MPI with Zoltan, built when both are
# there (SPHCAST_MPI); the serial build and its tests do not need them.
find_package(MPI COMPONENTS CXX QUIET)
find_library(ZOLTAN_LIB trilinos_zoltan)
find_path(ZOLTAN_INCLUDE_DIR zoltan.h PATH_SUFFIXES trilinos)
if(MPI_CXX_FOUND AND ZOLTAN_LIB AND ZOLTAN_INCLUDE_DIR)
  set(SPHCAST_MPI_DEFAULT ON)
else()
  set(SPHCAST_MPI_DEFAULT OFF)
endif()
option(SPHCAST_MPI "Build the MPI + Zoltan domain decomposition" ${SPHCAST_MPI_DEFAULT})
set(SPHCAST_RUN_LINKS sphcast_setup sphcast_pictures)
if(SPHCAST_MPI)
  sphcast_layer(sphcast_distributed DIRS distributed LINKS sphcast_core MPI::MPI_CXX ${ZOLTAN_LIB})
  target_include_directories(sphcast_distributed SYSTEM PRIVATE ${ZOLTAN_INCLUDE_DIR})
  list(APPEND SPHCAST_RUN_LINKS sphcast_distributed)
endif()
sphcast_layer(sphcast_run DIRS run LINKS ${SPHCAST_RUN_LINKS})
if(SPHCAST_MPI)
  target_compile_definitions(sphcast_run PUBLIC SPHCAST_MPI=1)
endif()
target_compile_definitions(sphcast_run PUBLIC SPHCAST_VERSION="${PROJECT_VERSION}")
# Everything, for the CLI and the tests.
add_library(sphcast_lib INTERFACE)
target_link_libraries(sphcast_lib INTERFACE sphcast_run)

add_executable(sphcast apps/sphcast/main.cpp)
target_link_libraries(sphcast PRIVATE sphcast_lib)

enable_testing()
find_package(GTest REQUIRED)
file(GLOB SPHCAST_TESTS CONFIGURE_DEPENDS tests/unit/*.cpp tests/validation/*.cpp)
# The fuzz targets, shared by the unit tests and the longer-running sphcast_fuzz (`make fuzz`).
file(GLOB SPHCAST_FUZZ_SOURCES CONFIGURE_DEPENDS tests/fuzz/*.cpp)
list(FILTER SPHCAST_FUZZ_SOURCES EXCLUDE REGEX "/main\\.cpp$")
add_library(sphcast_fuzz_lib STATIC ${SPHCAST_FUZZ_SOURCES})
target_link_libraries(sphcast_fuzz_lib PUBLIC sphcast_lib)
add_executable(sphcast_fuzz tests/fuzz/main.cpp)
target_link_libraries(sphcast_fuzz PRIVATE sphcast_fuzz_lib)
target_compile_definitions(sphcast_fuzz PRIVATE SPHCAST_SOURCE_DIR="${CMAKE_SOURCE_DIR}")

add_executable(sphcast_tests ${SPHCAST_TESTS})
target_link_libraries(sphcast_tests PRIVATE sphcast_lib sphcast_fuzz_lib GTest::gtest GTest::gtest_main)
target_compile_definitions(sphcast_tests PRIVATE
  SPHCAST_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
  SPHCAST_BINARY="$<TARGET_FILE:sphcast>")
add_dependencies(sphcast_tests sphcast)
include(GoogleTest)
# Sanitized binaries list their tests only when ctest runs, so the build never runs them.
if(SPHCAST_SANITIZE)
  set(SPHCAST_DISCOVERY_MODE PRE_TEST)
else()
  set(SPHCAST_DISCOVERY_MODE POST_BUILD)
endif()
gtest_discover_tests(sphcast_tests DISCOVERY_TIMEOUT 60 DISCOVERY_MODE ${SPHCAST_DISCOVERY_MODE} PROPERTIES TIMEOUT 900)

# Each layer includes only the layers below it (docs/architecture.md).
add_test(NAME Layering.IncludesFollowTheLayers COMMAND /usr/bin/python3 ${CMAKE_SOURCE_DIR}/tests/tools/check_layers.py ${CMAKE_SOURCE_DIR}/src)

# The solver core's own tests link the core library only: it builds and runs without CAD,
# DXF, YAML or cairo.
file(GLOB SPHCAST_CORE_TESTS CONFIGURE_DEPENDS tests/core/*.cpp)
add_executable(sphcast_core_tests ${SPHCAST_CORE_TESTS})
target_link_libraries(sphcast_core_tests PRIVATE sphcast_core GTest::gtest GTest::gtest_main)
gtest_discover_tests(sphcast_core_tests DISCOVERY_TIMEOUT 60 DISCOVERY_MODE ${SPHCAST_DISCOVERY_MODE} PROPERTIES TIMEOUT 900)

# The decomposition's tests under mpirun on 1, 2 and 4 processes (oversubscribed on a small machine).
if(SPHCAST_MPI)
  file(GLOB SPHCAST_MPI_TESTS CONFIGURE_DEPENDS tests/mpi/*.cpp)
  add_executable(sphcast_mpi_tests ${SPHCAST_MPI_TESTS})
  target_link_libraries(sphcast_mpi_tests PRIVATE sphcast_lib GTest::gtest)
  target_compile_definitions(sphcast_mpi_tests PRIVATE SPHCAST_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
  foreach(np 1 2 4)
    add_test(NAME Decomposition.Processes${np}
             COMMAND ${MPIEXEC_EXECUTABLE} --oversubscribe -np ${np} $<TARGET_FILE:sphcast_mpi_tests>)
    set_tests_properties(Decomposition.Processes${np} PROPERTIES TIMEOUT 900
      ENVIRONMENT "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1;OMP_NUM_THREADS=1;GOMP_SPINCOUNT=2000")
  endforeach()
  add_test(NAME Decomposition.CliRunsMatchOneProcess
           COMMAND /usr/bin/python3 ${CMAKE_SOURCE_DIR}/tests/mpi/cli_runs.py $<TARGET_FILE:sphcast> ${MPIEXEC_EXECUTABLE} ${CMAKE_SOURCE_DIR})
  set_tests_properties(Decomposition.CliRunsMatchOneProcess PROPERTIES TIMEOUT 1200)
endif()

find_package(benchmark QUIET)
if(benchmark_FOUND)
  file(GLOB SPHCAST_BENCH CONFIGURE_DEPENDS bench/*.cpp)
  add_executable(sphcast_bench ${SPHCAST_BENCH})
  target_link_libraries(sphcast_bench PRIVATE sphcast_lib benchmark::benchmark)
  target_compile_definitions(sphcast_bench PRIVATE SPHCAST_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
endif()
