# libFuzzer targets, one per input path (EIGENHAND_FUZZ=ON with clang; run by
# tools/ci/fuzz.sh; results in README.md). Each links only what it loads.

# Coverage instrumentation for the code that reads input (flags.cmake): the
# strict YAML layer, the loaders and what they check the loaded objects with.
set(eigenhand_fuzzed_sources
  io/strict_yaml.cpp io/yaml_tree.cpp io/yaml_fast_scanner.cpp
  model/linear_expr.cpp model/hand_model.cpp model/design_loader.cpp model/kinematics.cpp model/tendon.cpp
  pool/pool_loader.cpp pool/planar_objects.cpp contact/soft_finger.cpp
  design/optimize_spec.cpp sweep/sweep_spec.cpp planner/eigengrasps.cpp planner/posture_pca.cpp
  planner/interactive_planner.cpp io/csv_fields.cpp
  geometry/mesh.cpp geometry/obj_reader.cpp geometry/ply_reader.cpp)
list(TRANSFORM eigenhand_fuzzed_sources PREPEND ${PROJECT_SOURCE_DIR}/lib/)
# They skip the library's precompiled header (cmake/precompiled_headers.cmake): clang refuses a PCH compiled
# without the coverage flag.
set_source_files_properties(${eigenhand_fuzzed_sources} DIRECTORY ${PROJECT_SOURCE_DIR}/lib
  PROPERTIES COMPILE_OPTIONS -fsanitize=fuzzer-no-link SKIP_PRECOMPILE_HEADERS ON)

function(eigenhand_fuzzer name source)
  add_executable(${name} ${source})
  target_link_libraries(${name} PRIVATE ${ARGN})
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR})
  target_compile_definitions(${name} PRIVATE EIGENHAND_DATA_DIR="${EIGENHAND_DATA_DIR}")
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/fuzz)
  set_property(GLOBAL APPEND PROPERTY EIGENHAND_FUZZERS ${name})
endfunction()

eigenhand_fuzzer(fuzz_pool fuzz_pool.cpp eigenhand_pool)
eigenhand_fuzzer(fuzz_design_spec fuzz_design_spec.cpp eigenhand_pool)
eigenhand_fuzzer(fuzz_urdf fuzz_urdf.cpp eigenhand_pool)
eigenhand_fuzzer(fuzz_mesh fuzz_mesh.cpp eigenhand_geometry)
eigenhand_fuzzer(fuzz_obj fuzz_mesh.cpp eigenhand_geometry)
target_compile_definitions(fuzz_obj PRIVATE EIGENHAND_FUZZ_OBJ=1)
eigenhand_fuzzer(fuzz_ply fuzz_mesh.cpp eigenhand_geometry)
target_compile_definitions(fuzz_ply PRIVATE EIGENHAND_FUZZ_PLY=1)
eigenhand_fuzzer(fuzz_optimize_spec fuzz_optimize_spec.cpp eigenhand_design)
eigenhand_fuzzer(fuzz_planar_objects fuzz_planar_objects.cpp eigenhand_pool)
eigenhand_fuzzer(fuzz_sweep_spec fuzz_sweep_spec.cpp eigenhand_sweep)
eigenhand_fuzzer(fuzz_eigengrasps fuzz_eigengrasps.cpp eigenhand_planner)
eigenhand_fuzzer(fuzz_postures_csv fuzz_postures_csv.cpp eigenhand_planner)
eigenhand_fuzzer(fuzz_operator_stream fuzz_operator_stream.cpp eigenhand_planner)

get_property(fuzzers GLOBAL PROPERTY EIGENHAND_FUZZERS)
add_custom_target(fuzzers DEPENDS ${fuzzers})
