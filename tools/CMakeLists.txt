# NLopt and Qhull for --version (their version strings); found here too: imported targets are per folder.
find_package(NLopt 2.7 REQUIRED CONFIG)

add_executable(eigenhand
  eigenhand/main.cpp
  eigenhand/cli_common.cpp
  eigenhand/progress.cpp
  eigenhand/option_checks.cpp
  eigenhand/analyze_command.cpp
  eigenhand/bench_command.cpp
  eigenhand/bench/analyze.cpp
  eigenhand/bench/optimize.cpp
  eigenhand/bench/candidates.cpp
  eigenhand/bench/anneal.cpp
  eigenhand/bench/interactive.cpp
  eigenhand/bench/validate.cpp
  eigenhand/bench/pool_load.cpp
  eigenhand/pool_command.cpp
  eigenhand/optimize_command.cpp
  eigenhand/contact_command.cpp
  eigenhand/quality_command.cpp
  eigenhand/stiffness_command.cpp
  eigenhand/closing_options.cpp
  eigenhand/simulate_command.cpp
  eigenhand/candidates_command.cpp
  eigenhand/sweep_command.cpp
  eigenhand/eigengrasps_command.cpp
  eigenhand/plan_command.cpp
  eigenhand/plan_inputs.cpp
  eigenhand/plan_interactive.cpp
  eigenhand/export_command.cpp
  eigenhand/validate_command.cpp
  eigenhand/render_command.cpp
  eigenhand/view_command.cpp
  eigenhand/mpi_session.cpp
  eigenhand/version.cpp
  eigenhand/install_paths.cpp
  eigenhand/backend_modules.cpp
  eigenhand/module_loader.cpp
)
target_link_libraries(eigenhand PRIVATE eigenhand_testdata eigenhand_stiffness eigenhand_analysis eigenhand_design eigenhand_quality eigenhand_sim eigenhand_sweep eigenhand_validate eigenhand_planner eigenhand_render CLI11::CLI11 NLopt::nlopt Qhull::qhull_r yaml-cpp
  nlohmann_json::nlohmann_json)
# --version: the project's version, the checkout (git describe, at configure time) and the build type.
execute_process(COMMAND git describe --always --dirty --tags WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
                OUTPUT_VARIABLE EIGENHAND_GIT_DESCRIBE OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
if(NOT EIGENHAND_GIT_DESCRIBE)
  set(EIGENHAND_GIT_DESCRIBE "not a git checkout")
endif()
set_source_files_properties(eigenhand/version.cpp PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON COMPILE_DEFINITIONS
  "EIGENHAND_VERSION=\"${PROJECT_VERSION}\";EIGENHAND_GIT_DESCRIBE=\"${EIGENHAND_GIT_DESCRIBE}\";EIGENHAND_BUILD_TYPE=\"${CMAKE_BUILD_TYPE}\"")
if(EIGENHAND_UNITY_BUILD)
  # Two batches, so that both cores compile the CLI.
  set_target_properties(eigenhand PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 9)
endif()
# FCL, assimp, Ipopt and CHOLMOD: modules loaded on first use (cmake/backends.cmake), beside the binary.
set_target_properties(eigenhand PROPERTIES EIGENHAND_BACKEND_MODULES ON)
set_source_files_properties(eigenhand/backend_modules.cpp PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON COMPILE_DEFINITIONS
  "EIGENHAND_FCL_MODULE=\"$<TARGET_FILE_NAME:eigenhand_fcl>\";EIGENHAND_ASSIMP_MODULE=\"$<TARGET_FILE_NAME:eigenhand_assimp>\";EIGENHAND_IPOPT_MODULE=\"$<TARGET_FILE_NAME:eigenhand_ipopt>\";EIGENHAND_CHOLMOD_MODULE=\"$<TARGET_FILE_NAME:eigenhand_cholmod>\"")
add_dependencies(eigenhand eigenhand_fcl eigenhand_assimp eigenhand_ipopt eigenhand_cholmod)
target_link_libraries(eigenhand PRIVATE ${CMAKE_DL_LIBS})
# The binary sits at the top of the build folder: build/eigenhand.
set_target_properties(eigenhand PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
# MPI (Open MPI from Debian) for `mpirun -np N eigenhand sweep`: optional;
# without it a plain run works and a launched run says MPI is missing. The
# MPI calls live in a module loaded at run time (see mpi_plugin.cpp: Debian's
# sequential MUMPS defines stub MPI symbols that would shadow libmpi's).
find_package(MPI COMPONENTS CXX)
if(MPI_CXX_FOUND)
  add_library(eigenhand_mpi MODULE eigenhand/mpi_plugin.cpp)
  target_link_libraries(eigenhand_mpi PRIVATE MPI::MPI_CXX)
  set_target_properties(eigenhand_mpi PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
  add_dependencies(eigenhand eigenhand_mpi)
  target_compile_definitions(eigenhand PRIVATE EIGENHAND_MPI_MODULE="$<TARGET_FILE_NAME:eigenhand_mpi>")
  target_link_libraries(eigenhand PRIVATE ${CMAKE_DL_LIBS})
endif()
