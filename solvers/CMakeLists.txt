# Thin adapters over real solvers, one interface (qp_types.hpp, block_qp.hpp), one front door (solve.hpp).
add_library(eigenhand_solvers
  qp_types.cpp
  presolve.cpp
  active_set_lsq.cpp
  active_set_span.cpp
  active_set_reuse.cpp
  householder_kernels.cpp
  passive_qr_update.cpp
  ipopt_qp.cpp
  block_qp.cpp
  block_qp_ipopt.cpp
  block_qp_ipm.cpp
  block_qp_ipm_blocks.cpp
  solve.cpp
  sparse_cholesky.cpp
  synthetic_block_qp.cpp
  solver_versions.cpp
)
target_include_directories(eigenhand_solvers PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}> $<INSTALL_INTERFACE:include/eigenhand>)
# SuiteSparse ships no CMake config: CHOLMOD's header (in suitesparse/, which Eigen/CholmodSupport
# needs on the include path) and libraries by name; only cholmod_backend.cpp includes it.
find_path(CHOLMOD_INCLUDE_DIR cholmod.h PATH_SUFFIXES suitesparse REQUIRED)
find_library(CHOLMOD_LIBRARY cholmod REQUIRED)
find_library(SUITESPARSECONFIG_LIBRARY suitesparseconfig REQUIRED)
target_link_libraries(eigenhand_solvers PUBLIC Eigen3::Eigen)
eigenhand_precompiled_headers(eigenhand_solvers)
# CHOLMOD's calls: the backend cholmod (cmake/backends.cmake).
eigenhand_backend(cholmod SOURCE cholmod_backend.cpp INCLUDES ${CHOLMOD_INCLUDE_DIR} LIBS ${CHOLMOD_LIBRARY} ${SUITESPARSECONFIG_LIBRARY})
eigenhand_backend_link(eigenhand_solvers cholmod)
# Ipopt's calls: the backend ipopt (cmake/backends.cmake); solver_versions.cpp reads Ipopt's version from its headers.
set_source_files_properties(solver_versions.cpp PROPERTIES INCLUDE_DIRECTORIES "${IPOPT_INCLUDE_DIRS}")
eigenhand_backend(ipopt SOURCE ipopt_backend.cpp LIBS PkgConfig::IPOPT)
eigenhand_backend_link(eigenhand_solvers ipopt)
set_target_properties(eigenhand_solvers PROPERTIES EXPORT_NAME solvers)
add_library(eigenhand::solvers ALIAS eigenhand_solvers)
