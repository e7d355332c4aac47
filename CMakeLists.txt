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
option(EIGENHAND_UNITY_BUILD "Unity-build the tests, the eigenhand CLI, the Python module and render's writers" ON)
if(EIGENHAND_FUZZ)
  include(tests/fuzz/flags.cmake)
endif()
# lld links in about a third of GNU ld's CPU time (a test program: 0.13 s
# against 0.37 s; tools/ci/README.md): used with clang when ld.lld is there.
option(EIGENHAND_USE_LLD "Link with lld when the compiler is clang and ld.lld is installed" ON)
if(EIGENHAND_USE_LLD AND CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  include(CheckLinkerFlag)
  check_linker_flag(CXX "-fuse-ld=lld" EIGENHAND_LLD_WORKS)
  if(EIGENHAND_LLD_WORKS)
    add_link_options(-fuse-ld=lld)
  endif()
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

# The Python module (python/, docs/python.md): pybind11 from Debian's
# pybind11-dev, built for Debian's /usr/bin/python3 (it has NumPy and pytest)
# unless Python3_EXECUTABLE names another interpreter: the first python3 on a
# PATH may be one without NumPy (a pyenv build, say). ON when pybind11 and the
# interpreter's headers are found.
if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "Python interpreter of the eigenhand module and the Python tests")
endif()
find_package(Python3 COMPONENTS Interpreter Development.Module QUIET)
if(Python3_Development.Module_FOUND)
  find_package(pybind11 2.6 CONFIG QUIET)
endif()
# Not in the sanitized tree (EIGENHAND_FUZZ): an extension carrying ASan
# needs the ASan runtime loaded before the interpreter starts, which cannot
# be done safely with Python's own allocator and its other extensions.
if(pybind11_FOUND AND NOT EIGENHAND_FUZZ)
  option(EIGENHAND_PYTHON "Build the Python module eigenhand (python/, pybind11)" ON)
else()
  option(EIGENHAND_PYTHON "Build the Python module eigenhand (python/, pybind11)" OFF)
endif()
if(EIGENHAND_PYTHON AND NOT pybind11_FOUND)
  message(FATAL_ERROR "EIGENHAND_PYTHON needs pybind11 (Debian: pybind11-dev) and the headers of ${Python3_EXECUTABLE} (python3-dev)")
endif()
# The extension module links the static libraries: they are compiled as
# position-independent code then (the CLI and the tests are not affected).
if(EIGENHAND_PYTHON)
  set(CMAKE_POSITION_INDEPENDENT_CODE ON)
endif()
include(cmake/backends.cmake)
include(cmake/precompiled_headers.cmake)
add_subdirectory(solvers)
add_subdirectory(lib)
unset(CMAKE_POSITION_INDEPENDENT_CODE)
add_subdirectory(tests/support)  # eigenhand_testdata: seeded grasps for the tests and the benchmarks, not installed
add_subdirectory(tools)
if(EIGENHAND_PYTHON)
  add_subdirectory(python)
endif()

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
