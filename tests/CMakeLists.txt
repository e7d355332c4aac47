include(GoogleTest)

# A test program is its code, a static archive of its files linked whole (so
# that every test registers), and what the tree itself compiles into it:
# support/build_tree.cpp, the tree's eigenhand binary and whether the code
# under test is sanitized. The sanitized tree (tools/ci/sanitize.sh) does not
# instrument the test programs' own code, only the library and the CLI they
# test, so it can link the archives a plain tree of the same sources built
# (EIGENHAND_TEST_CODE_FROM) instead of compiling that code a second time.
set(EIGENHAND_TEST_CODE_FROM "" CACHE PATH
  "A build tree of these sources, with the same compiler, whose test programs' code archives this tree's test programs link")
if(EIGENHAND_TEST_CODE_FROM AND NOT EXISTS "${EIGENHAND_TEST_CODE_FROM}/CMakeCache.txt")
  message(FATAL_ERROR "EIGENHAND_TEST_CODE_FROM=${EIGENHAND_TEST_CODE_FROM}: not a configured build tree (no CMakeCache.txt)")
endif()
if(EIGENHAND_FUZZ)
  set(EIGENHAND_SANITIZED_TREE 1)
else()
  set(EIGENHAND_SANITIZED_TREE 0)
endif()
# Every test program's code archive, for building them alone in a plain tree.
add_custom_target(eigenhand_test_code)
# What this tree compiles into every test program itself (support/build_tree.hpp): one object for all of them.
add_library(eigenhand_build_tree OBJECT support/build_tree.cpp)
target_include_directories(eigenhand_build_tree PRIVATE ${CMAKE_SOURCE_DIR})
target_compile_definitions(eigenhand_build_tree PRIVATE EIGENHAND_BINARY_PATH="$<TARGET_FILE:eigenhand>"
  EIGENHAND_SANITIZED_TREE=${EIGENHAND_SANITIZED_TREE})

# eigenhand_test(NAME SOURCE... LIBS lib... [INCLUDES dir...] [OWN_CODE])
# OWN_CODE: always compiled by this tree (its code depends on this tree's options).
function(eigenhand_test name)
  cmake_parse_arguments(T "OWN_CODE" "" "LIBS;INCLUDES" ${ARGN})
  set(code ${name}_code)
  if(EIGENHAND_TEST_CODE_FROM AND NOT T_OWN_CODE)
    add_library(${code} STATIC IMPORTED)
    set_target_properties(${code} PROPERTIES IMPORTED_LOCATION "${EIGENHAND_TEST_CODE_FROM}/tests/lib${code}.a")
  else()
    add_library(${code} STATIC ${T_UNPARSED_ARGUMENTS})
    set_target_properties(${code} PROPERTIES ARCHIVE_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
    target_link_libraries(${code} PRIVATE ${T_LIBS} GTest::gtest)
    target_include_directories(${code} PRIVATE ${CMAKE_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR} ${T_INCLUDES})
    target_compile_definitions(${code} PRIVATE EIGENHAND_DATA_DIR="${EIGENHAND_DATA_DIR}")
    if(EIGENHAND_UNITY_BUILD)
      set_target_properties(${code} PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 0)
    endif()
    if(CMAKE_BUILD_TYPE MATCHES "^(Release|RelWithDebInfo)$")
      # The test programs' own code (set-ups, reference solutions, checks) at
      # -O1: the code under test keeps the build's -O3. test_design compiled
      # in 35% less CPU time (53 -> 35 s) and ran as fast (tools/ci/README.md).
      target_compile_options(${code} PRIVATE -O1)
    endif()
    if(EIGENHAND_FUZZ)
      # The sanitized tree: the code under test (the library and the CLI)
      # carries ASan + UBSan, the test programs' own code does not (it links
      # the runtimes): it compiled 37% faster so, measured on three test
      # programs (tools/ci/README.md).
      target_compile_options(${code} PRIVATE -fno-sanitize=all)
    endif()
    add_dependencies(eigenhand_test_code ${code})
  endif()
  add_executable(${name} $<TARGET_OBJECTS:eigenhand_build_tree>)
  if(CMAKE_VERSION VERSION_GREATER_EQUAL 3.24)
    target_link_libraries(${name} PRIVATE "$<LINK_LIBRARY:WHOLE_ARCHIVE,${code}>")
  else()
    target_link_libraries(${name} PRIVATE -Wl,--whole-archive ${code} -Wl,--no-whole-archive)
  endif()
  target_link_libraries(${name} PRIVATE ${T_LIBS} GTest::gtest_main)
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
endfunction()

eigenhand_test(test_solvers solvers/test_active_set_lsq.cpp solvers/test_ipopt_qp.cpp solvers/test_large_closing_qp.cpp
  solvers/test_event_qp_shortcuts.cpp solvers/test_degenerate_pinch_qp.cpp solvers/test_active_set_reuse.cpp
  LIBS eigenhand_solvers)
eigenhand_test(test_block_qp solvers/test_block_qp_ipm.cpp solvers/test_block_qp_sparse_kkt.cpp solvers/test_block_qp_ipm_kernels.cpp
  LIBS eigenhand_solvers)
# The active-set solver's steps, its updated factorization and the whole solver against a second, Eigen-based implementation.
eigenhand_test(test_active_set_reference solvers/test_active_set_reference.cpp solvers/reference_active_set_lsq.cpp
  solvers/test_passive_qr_update.cpp
  LIBS eigenhand_analysis eigenhand_testdata)
# The presolve of dependent equality rows and the solver front door (solvers/presolve.hpp, solvers/solve.hpp).
eigenhand_test(test_solver_front_door solvers/test_presolve_and_solve.cpp LIBS eigenhand_solvers)
# The per-grasp block builder (lib/blocks) against the separate passes, the linear actuation and the stop columns.
eigenhand_test(test_blocks blocks/test_grasp_blocks.cpp LIBS eigenhand_design eigenhand_blocks)
eigenhand_test(test_model model/test_kinematics_jacobians.cpp model/test_design_loader.cpp model/test_urdf_structure.cpp LIBS eigenhand_blocks eigenhand_pool eigenhand_geometry eigenhand_testdata)
# designs/human20, written by tools/hands/make_human20.py (regenerated byte-identically below).
eigenhand_test(test_human20 model/test_human20.cpp LIBS eigenhand_planner)
# designs/barrett3f, written by tools/hands/make_barrett3f.py (regenerated byte-identically below).
eigenhand_test(test_barrett3f model/test_barrett3f.cpp LIBS eigenhand_planner eigenhand_sim)
eigenhand_test(test_model_pulleys model/test_pulleys.cpp LIBS eigenhand_design eigenhand_pool)
# Hands written by their users: mimic joints, package:// meshes, mesh scale, the springs, parameters and folder rules.
eigenhand_test(test_user_hands model/test_user_hands.cpp LIBS eigenhand_validate eigenhand_sweep eigenhand_geometry eigenhand_pool)
eigenhand_test(test_sdm4f model/test_sdm4f.cpp LIBS eigenhand_pool urdfdom::urdfdom_model)
eigenhand_test(test_contact contact/test_wrench_samples.cpp LIBS eigenhand_pool)
eigenhand_test(test_soft_finger contact/test_soft_finger.cpp contact/test_soft_finger_pool.cpp LIBS eigenhand_pool)
eigenhand_test(test_analysis analysis/test_equilibrium.cpp analysis/test_solver_agreement.cpp analysis/test_shipped_pool.cpp
  analysis/test_degenerate_pinch.cpp
  LIBS eigenhand_analysis eigenhand_testdata)
# Scenes and pictures of grasps, and optimize's per-grasp plot (lib/render).
eigenhand_test(test_render render/test_scene.cpp render/test_svg.cpp render/test_render_run.cpp render/test_per_grasp_plot.cpp LIBS eigenhand_render eigenhand_geometry nlohmann_json::nlohmann_json)
eigenhand_test(test_render_cli render/test_render_cli.cpp LIBS eigenhand_io nlohmann_json::nlohmann_json)
add_dependencies(test_render_cli eigenhand)
# The built-in SVG rasterizer (lib/render/svg_raster) against hand-computed pixels and against rsvg-convert,
# on hand-made documents and on the main job's per_grasp.svg (decoded with libpng).
find_package(PNG REQUIRED)
eigenhand_test(test_svg_raster render/test_svg_raster.cpp LIBS eigenhand_render PNG::PNG)
add_dependencies(test_svg_raster eigenhand)
# The viewer page's writer, its scene check and the scene of a closing (lib/render/view_page, scene_check,
# closing_scene).
eigenhand_test(test_view_page view/test_view_page.cpp view/test_closing_scene.cpp LIBS eigenhand_render eigenhand_analysis nlohmann_json::nlohmann_json)
eigenhand_test(test_view_cli view/test_view_cli.cpp LIBS eigenhand_io nlohmann_json::nlohmann_json)
add_dependencies(test_view_cli eigenhand)
eigenhand_test(test_cli cli/test_bad_input.cpp LIBS eigenhand_io)
# Strict YAML: duplicate keys (in every loader), alias and nesting bounds, the file size cap, streamed lists; temporaries flushed together.
eigenhand_test(test_io io/test_strict_yaml.cpp io/test_yaml_fast_scanner.cpp io/test_duplicate_keys.cpp io/test_json_numbers.cpp io/test_atomic_file.cpp LIBS eigenhand_planner eigenhand_sweep eigenhand_design nlohmann_json::nlohmann_json)
add_dependencies(test_cli eigenhand)
eigenhand_test(test_design design/test_design_qp.cpp design/test_design_objectives.cpp design/test_ipm_matches_ipopt.cpp
  design/test_residual_solves.cpp solvers/reference_active_set_lsq.cpp LIBS eigenhand_design)
# Joint-limit stops: the pool key, the per-grasp and design QPs on a hand-derived pinch, and the
# closing's final verdicts against the analysis of the pools written from them.
eigenhand_test(test_stops analysis/test_stops.cpp pool/test_pool_stops.cpp sim/test_closing_pool_agreement.cpp
  LIBS eigenhand_sim eigenhand_design)
add_dependencies(test_stops eigenhand)
eigenhand_test(test_optimize_cli cli/test_optimize_cli.cpp LIBS eigenhand_io nlohmann_json::nlohmann_json)
add_dependencies(test_optimize_cli eigenhand)
# package:// through --package-path and ROS_PACKAGE_PATH, --mesh-units, a spec's relative paths from three folders.
eigenhand_test(test_user_hands_cli cli/test_user_hands_cli.cpp LIBS eigenhand_io)
add_dependencies(test_user_hands_cli eigenhand)
eigenhand_test(test_contact_cli cli/test_contact_cli.cpp LIBS eigenhand_pool)
add_dependencies(test_contact_cli eigenhand)
eigenhand_test(test_pool pool/test_planar_builder.cpp pool/test_pool_io.cpp pool/test_pool_limits.cpp pool/test_planar_hands.cpp
  pool/test_contact_geometry_check.cpp LIBS eigenhand_analysis eigenhand_quality)
add_dependencies(test_pool eigenhand)
eigenhand_test(test_quality quality/test_gws.cpp quality/test_quality_cli.cpp LIBS eigenhand_quality eigenhand_testdata)
add_dependencies(test_quality eigenhand)
# Geometry: mesh loading, curvature (both methods when CGAL is built), mesh-fitted pool contacts. Its own code in
# every tree: whether it tests CGAL's fit depends on the tree.
eigenhand_test(test_geometry geometry/test_curvature.cpp geometry/test_mesh_io.cpp geometry/test_mesh_pool.cpp geometry/test_obj_reader.cpp
  geometry/test_ply_reader.cpp geometry/test_mesh_closure.cpp geometry/test_nearest_point_tree.cpp contact/test_mesh_soft_contacts.cpp
  LIBS eigenhand_geometry eigenhand_pool OWN_CODE)
if(TARGET eigenhand_curvature_cgal)
  target_link_libraries(test_geometry PRIVATE eigenhand_curvature_cgal)
  target_link_libraries(test_geometry_code PRIVATE eigenhand_curvature_cgal)
  target_compile_definitions(test_geometry_code PRIVATE EIGENHAND_HAVE_CGAL=1)
endif()
# Test-object meshes (pools/objects, tools/objects/make_objects.py): closed, oriented, documented sizes; regenerated byte-identically.
eigenhand_test(test_object_meshes geometry/test_object_meshes.cpp LIBS eigenhand_geometry eigenhand_pool)
find_package(Python3 COMPONENTS Interpreter QUIET)
# Freshness checks (the generators still write the shipped files byte for
# byte); without a Python interpreter each is reported as skipped, not dropped.
function(eigenhand_regenerate_test name script dir)
  if(Python3_Interpreter_FOUND)
    add_test(NAME ${name} COMMAND ${Python3_EXECUTABLE} ${CMAKE_SOURCE_DIR}/${script} --check ${CMAKE_SOURCE_DIR}/${dir})
  else()
    add_test(NAME ${name} COMMAND ${CMAKE_COMMAND} -E echo "skipped: no Python 3 interpreter found at configure time")
    set_tests_properties(${name} PROPERTIES SKIP_REGULAR_EXPRESSION "skipped: ")
  endif()
endfunction()
eigenhand_regenerate_test(object_meshes_regenerate tools/objects/make_objects.py pools/objects)
eigenhand_regenerate_test(human20_regenerate tools/hands/make_human20.py designs/human20)
eigenhand_regenerate_test(barrett3f_regenerate tools/hands/make_barrett3f.py designs/barrett3f)
# tools/plot-sweep: sweep CSV -> Figure 6.4 contours; deterministic SVG; malformed CSV: exit 2, nothing written.
# Debian's python3 (python3-matplotlib, tools/setup.sh), as `eigenhand sweep` runs it.
add_test(NAME plot_sweep COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/tools/test_plot_sweep.py ${CMAKE_SOURCE_DIR}/tools/plot-sweep)
set_tests_properties(plot_sweep PROPERTIES TIMEOUT 120 COST 50)
# Soft contact from a mesh (load + fit + e_z), both methods: a report, not a test.
if(EIGENHAND_BUILD_BENCHMARKS)
  add_executable(bench_curvature geometry/bench_curvature.cpp)
  target_link_libraries(bench_curvature PRIVATE eigenhand_geometry eigenhand_pool)
  target_include_directories(bench_curvature PRIVATE ${CMAKE_SOURCE_DIR})
  if(TARGET eigenhand_curvature_cgal)
    target_link_libraries(bench_curvature PRIVATE eigenhand_curvature_cgal)
    target_compile_definitions(bench_curvature PRIVATE EIGENHAND_HAVE_CGAL=1)
  endif()
endif()
# Quasistatic closing (Algorithm 2), geometry queries, candidates.
eigenhand_test(test_sim sim/test_closing.cpp sim/test_closing_data.cpp sim/test_candidates.cpp sim/test_collision.cpp geometry/test_box_distance.cpp
               geometry/test_box_distance_pruned.cpp geometry/test_contact_patch_pruned.cpp sim/test_approach_bounds.cpp LIBS eigenhand_sim)
eigenhand_test(test_sweep sweep/test_sweep.cpp LIBS eigenhand_sweep)
# The commands' library pipelines (simulate, candidates, sweep, planar pools, plan, validate): what each
# returns against what the CLI writes for the same input, values known without the code, and bad input.
eigenhand_test(test_pipelines sim/test_sim_pipelines.cpp sim/test_candidate_ranking.cpp sweep/test_sweep_pipeline.cpp pool/test_planar_pool_pipeline.cpp
  planner/test_plan_pipeline.cpp validate/test_single_validation.cpp
  LIBS eigenhand_sim eigenhand_sweep eigenhand_planner eigenhand_validate nlohmann_json::nlohmann_json)
add_dependencies(test_pipelines eigenhand)
eigenhand_test(test_sweep_cli cli/test_sweep_cli.cpp LIBS eigenhand_io)
add_dependencies(test_sweep_cli eigenhand)
# Hardening: byte-identical outputs over runs and threads; SIGKILL never leaves a partial output.
eigenhand_test(test_hardening_cli cli/test_determinism.cpp cli/test_crash_safety.cpp LIBS eigenhand_io)
add_dependencies(test_hardening_cli eigenhand)
# --version and --progress, shared by every command; the backends' modules loaded on first use.
eigenhand_test(test_cli_basics cli/test_cli_basics.cpp cli/test_backend_modules.cpp LIBS eigenhand_io)
add_dependencies(test_cli_basics eigenhand)
# The output policy: inputs never overwritten, user files never deleted, symlinks written through, signals clean up.
eigenhand_test(test_output_policy cli/test_output_policy.cpp LIBS eigenhand_io)
add_dependencies(test_output_policy eigenhand)
# Inputs the fuzz targets (tests/fuzz, tools/ci/fuzz.sh) found, now input errors.
eigenhand_test(test_fuzz_regressions fuzz/test_fuzz_regressions.cpp fuzz/test_tinyxml_padding.cpp LIBS eigenhand_pool eigenhand_geometry eigenhand_sweep eigenhand_planner ${TINYXML_LIBRARY}
  INCLUDES ${TINYXML_INCLUDE_DIR})
# Eigengrasp planning: subspaces, PCA fit, annealing (A.1)-(A.3), contact energy (4.5)-(4.6) and its bound.
eigenhand_test(test_planner planner/test_eigengrasps.cpp planner/test_posture_pca.cpp planner/test_annealing.cpp
  planner/test_contact_energy.cpp planner/test_potential_quality.cpp planner/test_grasp_planner.cpp
  planner/test_interactive_planner.cpp planner/test_oriented_box.cpp planner/test_energy_bound.cpp LIBS eigenhand_planner)
eigenhand_test(test_planner_cli planner/test_planner_cli.cpp LIBS eigenhand_planner)
add_dependencies(test_planner_cli eigenhand)
# Dynamic validation in MuJoCo: MJCF export, rest postures and tendon torques against the model, rollouts.
eigenhand_test(test_validate validate/test_mjcf_export.cpp validate/test_mujoco_rollout.cpp validate/test_validation_table.cpp LIBS eigenhand_validate nlohmann_json::nlohmann_json)
eigenhand_test(test_validate_cli validate/test_validate_cli.cpp LIBS eigenhand_validate nlohmann_json::nlohmann_json)
add_dependencies(test_validate_cli eigenhand)
# Numerical robustness: every degenerate input a clear error or a reported status.
eigenhand_test(test_robustness robustness/test_degenerate_inputs.cpp LIBS eigenhand_sim eigenhand_design)
add_dependencies(test_robustness eigenhand)
# The documentation (docs/writing-docs.md): README.md and docs/*.md, their links and repository paths, and every
# block marked runnable, run against the built CLI in a copy of the repository. The sanitized tree checks the links
# and paths only: its slower binary would add minutes to CI for what the Release tree already runs.
if(EIGENHAND_FUZZ)
  set(EIGENHAND_DOCS_RUN --no-run)
endif()
# COST: ctest -j2 starts the longest tests first (a fresh tree has no timing record), so that none of them
# is left running alone at the end of the suite.
add_test(NAME docs_examples COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/docs/check_docs.py ${CMAKE_SOURCE_DIR}
  $<TARGET_FILE:eigenhand> ${EIGENHAND_DOCS_RUN} --skip docs/tutorial-own-hand.md)
set_tests_properties(docs_examples PROPERTIES TIMEOUT 300 COST 100)
# The installed package: cmake --install, examples/ built alone with find_package(eigenhand), the installed CLI.
add_test(NAME install_consumer COMMAND bash ${CMAKE_SOURCE_DIR}/tools/ci/consumer_test.sh ${CMAKE_SOURCE_DIR} ${CMAKE_BINARY_DIR})
set_tests_properties(install_consumer PROPERTIES TIMEOUT 600 COST 90)
# The own-hand tutorial apart, so that the two run side by side.
add_test(NAME docs_tutorial_own_hand COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/docs/check_docs.py ${CMAKE_SOURCE_DIR}
  $<TARGET_FILE:eigenhand> ${EIGENHAND_DOCS_RUN} --only docs/tutorial-own-hand.md)
set_tests_properties(docs_tutorial_own_hand PROPERTIES TIMEOUT 300 COST 100)
# No work-item numbers and no references to files outside the repository in any tracked file.
add_test(NAME tracked_words COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/docs/check_words.sh ${CMAKE_SOURCE_DIR})
# The one thread pool.
eigenhand_test(test_parallel_for parallel/test_parallel_for.cpp LIBS eigenhand_parallel)
# Numeric command-line options: finite and within their stated physical ranges.
eigenhand_test(test_numeric_options robustness/test_numeric_options.cpp)
add_dependencies(test_numeric_options eigenhand)
# Spec values outside the design's ranges or outside physics: refused at load with the line.
eigenhand_test(test_spec_ranges robustness/test_spec_ranges.cpp)
add_dependencies(test_spec_ranges eigenhand)
# Extreme but finite values: the limit's answer or a refusal with the range, never a NaN verdict.
eigenhand_test(test_extreme_values robustness/test_extreme_values.cpp LIBS eigenhand_analysis)
add_dependencies(test_extreme_values eigenhand)
# Input files that do not describe what they claim: open or inside-out meshes, URDFs that are not one tree.
eigenhand_test(test_input_files_cli robustness/test_input_files_cli.cpp)
add_dependencies(test_input_files_cli eigenhand)
# The Python module (python/, docs/python.md): tests/python with pytest, against the built CLI, in
# Debian's interpreter (Python3_EXECUTABLE). Never in the sanitized tree (the module is not built there:
# see EIGENHAND_PYTHON in the top-level CMakeLists.txt).
if(EIGENHAND_PYTHON)
  add_test(NAME python_module COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/python)
  set_tests_properties(python_module PROPERTIES TIMEOUT 300 COST 50 ENVIRONMENT
    "PYTHONPATH=${CMAKE_BINARY_DIR}/python;EIGENHAND_BINARY=$<TARGET_FILE:eigenhand>;PYTHONDONTWRITEBYTECODE=1")
endif()

# eigenhand view in headless Chromium (software WebGL, no network): the page's meshes, contacts, cones, forces
# and closing for the fixture tests/view/fixtures/two_grasps.json and for pools/gripper2f-basics.yaml, and
# screenshots that are not blank. Skipped (exit 77) where Chromium is not installed.
add_test(NAME viewer_browser COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/view/test_viewer_browser.py
  $<TARGET_FILE:eigenhand> ${CMAKE_SOURCE_DIR})
set_tests_properties(viewer_browser PROPERTIES TIMEOUT 180 COST 50 SKIP_RETURN_CODE 77)
# Grasp stiffness (lib/stiffness): a hand-derived pinch, the nonlinear compliant equilibrium against K^-1 w,
# symmetry, definiteness and frame invariance on the shipped pools.
eigenhand_test(test_stiffness stiffness/test_pinch_stiffness.cpp stiffness/test_stiffness_nonlinear.cpp
  stiffness/test_stiffness_properties.cpp stiffness/test_stiffness_cli.cpp LIBS eigenhand_stiffness nlohmann_json::nlohmann_json)
add_dependencies(test_stiffness eigenhand)
# K against the object's displacement in MuJoCo under a small force (the export and MuJoCo 2.2 of lib/validate).
eigenhand_test(test_stiffness_mujoco stiffness/test_stiffness_mujoco.cpp LIBS eigenhand_stiffness eigenhand_validate)
