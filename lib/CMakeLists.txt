# eigenhand_io: strict YAML reading, atomic output files.
add_library(eigenhand_io io/strict_yaml.cpp io/atomic_file.cpp)
target_include_directories(eigenhand_io PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(eigenhand_io PUBLIC Eigen3::Eigen yaml-cpp)

# eigenhand_core: hand model, pools, contact models, per-grasp blocks.
add_library(eigenhand_core
  model/linear_expr.cpp
  model/hand_model.cpp
  model/design_loader.cpp
  model/kinematics.cpp
  model/tendon.cpp
  pool/pool_loader.cpp
  contact/wrench_samples.cpp
  pool/random_grasps.cpp
  grasp/grasp_blocks.cpp
  grasp/feasible_grasps.cpp
  pool/planar_objects.cpp pool/planar_builder.cpp pool/transpose.cpp pool/pool_writer.cpp
)
target_include_directories(eigenhand_core PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(eigenhand_core PUBLIC eigenhand_io Eigen3::Eigen PRIVATE urdfdom::urdfdom_model)

# eigenhand_analysis: per-grasp equilibrium QP and its reports.
add_library(eigenhand_analysis
  analysis/equilibrium.cpp
  analysis/pool_analysis.cpp
  analysis/report.cpp
  analysis/form_closure.cpp
)
target_include_directories(eigenhand_analysis PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(eigenhand_analysis PUBLIC eigenhand_core eigenhand_solvers Threads::Threads
  PRIVATE nlohmann_json::nlohmann_json)

# eigenhand_design: linear-in-parameter actuation and the global design QP.
add_library(eigenhand_design
  design/linear_actuation.cpp
  design/design_problem.cpp
  design/optimize_spec.cpp
  design/design_writer.cpp
  design/optimize_report.cpp
)
target_include_directories(eigenhand_design PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(eigenhand_design PUBLIC eigenhand_core eigenhand_solvers PRIVATE nlohmann_json::nlohmann_json)
