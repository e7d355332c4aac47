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

# Where the shipped designs and pools live, so that `eigenhand analyze` runs
# with no arguments from any working directory.
set(EIGENHAND_DATA_DIR "${CMAKE_CURRENT_SOURCE_DIR}")

find_package(PkgConfig REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
pkg_check_modules(IPOPT REQUIRED IMPORTED_TARGET ipopt)
find_package(urdfdom REQUIRED CONFIG)
find_package(yaml-cpp 0.7 REQUIRED CONFIG)
find_package(CLI11 REQUIRED CONFIG)
find_package(nlohmann_json 3 REQUIRED CONFIG)
find_package(Threads REQUIRED)

add_subdirectory(solvers)
add_subdirectory(lib)
add_subdirectory(tools)

if(EIGENHAND_BUILD_TESTS)
  enable_testing()
endif()
add_subdirectory(examples)
if(EIGENHAND_BUILD_TESTS)
  find_package(GTest REQUIRED CONFIG)
  add_subdirectory(tests)
endif()
