cmake_minimum_required(VERSION 3.22)
project(eigenhand VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
add_compile_options(-Wall -Wextra -Wno-unused-parameter)

option(EIGENHAND_BUILD_TESTS "Build the test suite" ON)
option(EIGENHAND_BUILD_BENCHMARKS "Build Google Benchmark binaries" ON)
# CGAL's jet fitting is GPL-3+: it lives in its own optional target (README, "Solvers and licenses").
option(EIGENHAND_WITH_CGAL "Build eigenhand_curvature_cgal (CGAL jet fitting, GPL-3+) if CGAL is found" ON)
# libFuzzer targets (tests/fuzz, run by tools/ci/fuzz.sh): clang only; ASan + UBSan on every target.
option(EIGENHAND_FUZZ "Build the libFuzzer targets in tests/fuzz (clang)" OFF)
# Unity builds of the test programs and the CLI: their files share most of
# their template instances (GoogleTest, Eigen, CLI11), and compiling each of
# them once per batch instead of once per file roughly halved those targets'
# compile time (tools/ci/README.md). The library's own files stay one per
# translation unit (their heavy solver files compile in parallel).
option(EIGENHAND_UNITY_BUILD "Unity-build the tests and the eigenhand CLI" ON)
if(EIGENHAND_FUZZ)
  include(tests/fuzz/flags.cmake)
endif()

# Where the tests and the in-tree example read the shipped designs and pools
# (the CLI finds them at run time: tools/eigenhand/install_paths.hpp).
set(EIGENHAND_DATA_DIR "${CMAKE_CURRENT_SOURCE_DIR}")

find_package(PkgConfig REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
pkg_check_modules(IPOPT REQUIRED IMPORTED_TARGET ipopt)
find_package(urdfdom REQUIRED CONFIG)
find_package(yaml-cpp 0.7 REQUIRED CONFIG)
find_package(CLI11 REQUIRED CONFIG)
find_package(nlohmann_json 3 REQUIRED CONFIG)
find_package(Qhull REQUIRED CONFIG)
find_package(Threads REQUIRED)
find_package(assimp 5 REQUIRED CONFIG)
if(EIGENHAND_WITH_CGAL)
  find_package(CGAL 5.5 QUIET)
  if(CGAL_FOUND)
    include(CGAL_Eigen3_support)  # CGAL::Eigen3_support; without it: "wrong number of template arguments"
  else()
    message(STATUS "CGAL 5.5 not found: building without eigenhand_curvature_cgal")
  endif()
endif()

add_subdirectory(solvers)
add_subdirectory(lib)
add_subdirectory(tests/support)  # eigenhand_testdata: seeded grasps for the tests and the benchmarks, not installed
add_subdirectory(tools)

if(EIGENHAND_BUILD_TESTS)
  enable_testing()
endif()
add_subdirectory(examples)
if(EIGENHAND_BUILD_TESTS)
  find_package(GTest REQUIRED CONFIG)
  add_subdirectory(tests)
endif()
if(EIGENHAND_FUZZ)
  add_subdirectory(tests/fuzz)
endif()
include(cmake/install.cmake)
