# Thin adapters over real solvers, one interface (qp_types.hpp, block_qp.hpp), one front door (solve.hpp).
add_library(eigenhand_solvers
  qp_types.cpp
  presolve.cpp
  active_set_lsq.cpp
  householder_kernels.cpp
  ipopt_qp.cpp
  block_qp.cpp
  block_qp_ipopt.cpp
  block_qp_ipm.cpp
  block_qp_ipm_blocks.cpp
  solve.cpp
  solver_versions.cpp
)
target_include_directories(eigenhand_solvers PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}> $<INSTALL_INTERFACE:include/eigenhand>)
target_link_libraries(eigenhand_solvers PUBLIC Eigen3::Eigen PRIVATE PkgConfig::IPOPT)
set_target_properties(eigenhand_solvers PROPERTIES EXPORT_NAME solvers)
add_library(eigenhand::solvers ALIAS eigenhand_solvers)
