cmake_minimum_required(VERSION 3.22)
project(ifom_fleet_simulator VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

# RelWithDebInfo (the build the scripts, the tests and the benchmarks use) with line
# tables only (-g1: function names, files and lines for perf, gdb backtraces and
# sanitizers; no local variables): a clean build takes about a quarter less compile time
# than with -g (docs/performance.md, "Build time"). ON gives CMake's full -g back.
option(IFOM_FULL_DEBUG_INFO "RelWithDebInfo with full debug info (-g) instead of line tables (-g1)" OFF)
if(NOT IFOM_FULL_DEBUG_INFO)
  add_compile_options($<$<CONFIG:RelWithDebInfo>:-g1>)
endif()

# Unity translation units (CMake's, up to 8 source files each) for every target: the
# headers (Fast DDS, CLI11, yaml-cpp, gtest, Eigen) are parsed and
# their inline code compiled once per batch instead of once per file (docs/performance.md,
# "Build time"). The files of one target therefore share one anonymous namespace: a name
# defined in two of them is a redefinition error (tests/README.md, and the two sources
# that keep a type of their anonymous namespace in a class, which build alone). OFF
# builds every file alone (to find which file a unity error comes from).
option(IFOM_UNITY_BUILD "Compile the targets as unity translation units" ON)
set(CMAKE_UNITY_BUILD ${IFOM_UNITY_BUILD})
set(CMAKE_UNITY_BUILD_BATCH_SIZE 8)

option(IFOM_WERROR "Treat warnings in the project's own code as errors (the project's scripts and CI set ON)" OFF)
option(IFOM_BUILD_TESTS "Build the tests" ON)
# The fuzz build (tools/fuzz/run_fuzz.sh configures it with clang, tests off): every
# target compiled for libFuzzer under AddressSanitizer and UndefinedBehaviorSanitizer;
# only the fuzz targets (tools/fuzz) are built in it.
option(IFOM_FUZZ "Build for the libFuzzer targets of tools/fuzz (clang only)" OFF)
if(IFOM_FUZZ)
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=all
                      -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(fastcdr REQUIRED)
find_package(fastrtps REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(SUNDIALS 6 REQUIRED COMPONENTS cvode nvecserial sunlinsoldense sunmatrixdense)
find_package(yaml-cpp REQUIRED)
find_package(CLI11 2 REQUIRED CONFIG)         # libcli11-dev: every program's command line
find_package(nlohmann_json 3 REQUIRED CONFIG) # nlohmann-json3-dev: the report's JSON
find_package(Threads REQUIRED)

# Warning flags for the project's own targets (generated IDL code is exempt).
add_library(ifom_warnings INTERFACE)
target_compile_options(ifom_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow -Wconversion
                                               -Wno-sign-conversion)
if(IFOM_WERROR)
  target_compile_options(ifom_warnings INTERFACE -Werror)
endif()

# Paths the programs find their data at by default (overridable on the command line).
set(IFOM_SOURCE_DIR ${CMAKE_CURRENT_SOURCE_DIR})
set(IFOM_QOS_PROFILES ${CMAKE_CURRENT_SOURCE_DIR}/config/qos_profiles.xml)

add_subdirectory(idl)
add_subdirectory(common)
add_subdirectory(vehicle_plant)
add_subdirectory(vobc)
add_subdirectory(ats)
add_subdirectory(oc)
add_subdirectory(tools)

if(IFOM_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  include(GoogleTest)
  add_subdirectory(tests)
endif()
