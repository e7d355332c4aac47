include(GoogleTest)

# eigenhand_test(NAME SOURCE... LIBS lib...)
function(eigenhand_test name)
  cmake_parse_arguments(T "" "" "LIBS" ${ARGN})
  add_executable(${name} ${T_UNPARSED_ARGUMENTS})
  target_link_libraries(${name} PRIVATE ${T_LIBS} GTest::gtest_main)
  target_include_directories(${name} PRIVATE ${CMAKE_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_definitions(${name} PRIVATE EIGENHAND_DATA_DIR="${EIGENHAND_DATA_DIR}")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
endfunction()

eigenhand_test(test_solvers solvers/test_active_set_lsq.cpp solvers/test_ipopt_qp.cpp LIBS eigenhand_solvers)
eigenhand_test(test_model model/test_kinematics_jacobians.cpp model/test_design_loader.cpp LIBS eigenhand_core)
eigenhand_test(test_contact contact/test_wrench_samples.cpp LIBS eigenhand_core)
eigenhand_test(test_analysis analysis/test_equilibrium.cpp analysis/test_solver_agreement.cpp
  LIBS eigenhand_analysis)
