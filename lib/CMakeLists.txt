# eigenhand_io: strict YAML reading, CSV fields, XML text for TinyXML, atomic output files; and the one
# thread pool (lib/parallel/parallel_for) that every module shares.
add_library(eigenhand_io io/strict_yaml.cpp io/yaml_tree.cpp io/yaml_fast_scanner.cpp io/atomic_file.cpp io/output_plan.cpp io/run_cleanup.cpp io/json_numbers.cpp io/xml_text.cpp io/csv_fields.cpp io/pose_text.cpp
  parallel/parallel_for.cpp)
target_include_directories(eigenhand_io PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}> $<INSTALL_INTERFACE:include/eigenhand>)
target_link_libraries(eigenhand_io PUBLIC Eigen3::Eigen yaml-cpp Threads::Threads)

# eigenhand_mesh: triangle meshes (own OBJ and PLY readers, assimp for OFF/STL), tessellated primitives, oriented boxes and the Eigen curvature fit.
add_library(eigenhand_mesh geometry/mesh.cpp geometry/primitives.cpp geometry/mesh_closure.cpp geometry/oriented_box.cpp geometry/obj_reader.cpp geometry/ply_reader.cpp geometry/curvature_eigen.cpp)
target_include_directories(eigenhand_mesh PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}> $<INSTALL_INTERFACE:include/eigenhand>)
target_link_libraries(eigenhand_mesh PUBLIC Eigen3::Eigen PRIVATE assimp::assimp)

# eigenhand_curvature_cgal: CGAL's jet fitting (GPL-3+, heavy to compile), one
# file, optional; nothing else in the project links it.
if(EIGENHAND_WITH_CGAL AND TARGET CGAL::CGAL AND TARGET CGAL::Eigen3_support)
  add_library(eigenhand_curvature_cgal geometry/curvature_cgal.cpp)
  target_include_directories(eigenhand_curvature_cgal PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}> $<INSTALL_INTERFACE:include/eigenhand>)
  target_link_libraries(eigenhand_curvature_cgal PUBLIC eigenhand_mesh PRIVATE CGAL::CGAL CGAL::Eigen3_support)
endif()

# eigenhand_core: hand model, pools, contact models.
add_library(eigenhand_core
  model/linear_expr.cpp
  model/hand_model.cpp
  model/design_loader.cpp
  model/kinematics.cpp
  model/tendon.cpp
  model/urdf_structure.cpp
  model/package_path.cpp
  pool/pool_loader.cpp pool/contact_geometry_check.cpp
  contact/wrench_samples.cpp
  contact/soft_finger.cpp
  contact/mesh_soft_contacts.cpp
  pool/planar_objects.cpp pool/planar_builder.cpp pool/planar_outline.cpp pool/transpose.cpp pool/pool_writer.cpp
  model/link_shapes.cpp  # link collision meshes: the planar builder and the pool loader's geometry check read them
)
target_include_directories(eigenhand_core PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}> $<INSTALL_INTERFACE:include/eigenhand>)
target_link_libraries(eigenhand_core PUBLIC eigenhand_io Eigen3::Eigen PRIVATE urdfdom::urdfdom_model eigenhand_mesh)

# eigenhand_blocks: the per-grasp blocks, all from one builder (contact frames, G, J_c, J_c' D, tendon and
# spring torques, stop columns, the linear actuation B p + a), kinematics once per posture; and the
# generator of grasps feasible by construction that reads them.
add_library(eigenhand_blocks blocks/grasp_blocks.cpp blocks/linear_actuation.cpp)
target_include_directories(eigenhand_blocks PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}> $<INSTALL_INTERFACE:include/eigenhand>)
target_link_libraries(eigenhand_blocks PUBLIC eigenhand_core Eigen3::Eigen)

# eigenhand_analysis: per-grasp equilibrium QP and its reports.
add_library(eigenhand_analysis
  analysis/equilibrium.cpp
  analysis/pool_analysis.cpp
  analysis/report.cpp
  analysis/form_closure.cpp
  analysis/planar_pool_build.cpp
)
target_include_directories(eigenhand_analysis PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}> $<INSTALL_INTERFACE:include/eigenhand>)
target_link_libraries(eigenhand_analysis PUBLIC eigenhand_blocks eigenhand_core eigenhand_solvers Threads::Threads
  PRIVATE nlohmann_json::nlohmann_json)

# eigenhand_design: the global design QP.
add_library(eigenhand_design
  design/design_problem.cpp
  design/optimize_spec.cpp
  design/design_writer.cpp
  design/optimize_report.cpp
  design/design_objectives.cpp
  design/pool_verdicts.cpp
  design/optimize_pipeline.cpp
)
target_include_directories(eigenhand_design PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}> $<INSTALL_INTERFACE:include/eigenhand>)
target_link_libraries(eigenhand_design PUBLIC eigenhand_blocks eigenhand_core eigenhand_solvers eigenhand_analysis PRIVATE nlohmann_json::nlohmann_json)

# eigenhand_quality: grasp wrench space epsilon and volume (Qhull), LP form-closure check.
add_library(eigenhand_quality quality/gws.cpp quality/strict_closure.cpp quality/quality_report.cpp)
target_include_directories(eigenhand_quality PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}> $<INSTALL_INTERFACE:include/eigenhand>)
target_link_libraries(eigenhand_quality PUBLIC eigenhand_blocks eigenhand_core eigenhand_solvers PRIVATE Qhull::qhull_r nlohmann_json::nlohmann_json)

# eigenhand_stiffness: grasp stiffness, compliance, controllable internal forces and manipulability of
# compliant underactuated grasps about their equilibrium (docs/stiffness.md).
add_library(eigenhand_stiffness stiffness/contact_stiffness.cpp stiffness/grasp_stiffness.cpp stiffness/stiffness_quality.cpp
  stiffness/pool_stiffness.cpp stiffness/compliant_equilibrium.cpp stiffness/stiffness_report.cpp)
target_include_directories(eigenhand_stiffness PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}> $<INSTALL_INTERFACE:include/eigenhand>)
target_link_libraries(eigenhand_stiffness PUBLIC eigenhand_blocks eigenhand_analysis eigenhand_quality eigenhand_core PRIVATE nlohmann_json::nlohmann_json)

# eigenhand_geometry: FCL distance queries on the link collision meshes (model/link_shapes.cpp, in eigenhand_core).
find_package(fcl 0.7 REQUIRED CONFIG)
add_library(eigenhand_geometry geometry/collision.cpp geometry/contact_patch.cpp geometry/mesh_query.cpp geometry/box_triangle_distance.cpp)
target_include_directories(eigenhand_geometry PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}> $<INSTALL_INTERFACE:include/eigenhand>)
# TinyXML (zlib licence; liburdfdom-dev depends on it): model/link_shapes.cpp (in eigenhand_core) re-reads the
# URDF's <collision> elements, which urdfdom drops silently when it cannot parse them.
find_path(TINYXML_INCLUDE_DIR tinyxml.h REQUIRED)
find_library(TINYXML_LIBRARY tinyxml REQUIRED)
target_include_directories(eigenhand_geometry PRIVATE ${TINYXML_INCLUDE_DIR})
# ... and model/urdf_structure.cpp reads the link-joint tree with its line numbers.
target_include_directories(eigenhand_core PRIVATE ${TINYXML_INCLUDE_DIR})
target_link_libraries(eigenhand_core PRIVATE ${TINYXML_LIBRARY})
target_link_libraries(eigenhand_geometry PUBLIC eigenhand_mesh eigenhand_core PRIVATE fcl urdfdom::urdfdom_model ${TINYXML_LIBRARY})

# eigenhand_sim: quasistatic closing (thesis Algorithm 2) and candidate grasps.
add_library(eigenhand_sim sim/closing.cpp sim/candidates.cpp
  sim/object_mesh.cpp sim/simulate_run.cpp sim/simulate_report.cpp sim/candidates_run.cpp sim/candidates_report.cpp)
target_include_directories(eigenhand_sim PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}> $<INSTALL_INTERFACE:include/eigenhand>)
target_link_libraries(eigenhand_sim PUBLIC eigenhand_geometry eigenhand_analysis eigenhand_quality PRIVATE eigenhand_stiffness nlohmann_json::nlohmann_json)

# eigenhand_sweep: design-parameter grid sweeps over candidate grasps (thesis §6.4.1).
add_library(eigenhand_sweep sweep/sweep_spec.cpp sweep/sweep.cpp sweep/sweep_report.cpp sweep/design_search.cpp
  sweep/sweep_run.cpp)
target_include_directories(eigenhand_sweep PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}> $<INSTALL_INTERFACE:include/eigenhand>)
find_package(NLopt 2.7 REQUIRED CONFIG)
target_link_libraries(eigenhand_sweep PUBLIC eigenhand_sim PRIVATE nlohmann_json::nlohmann_json NLopt::nlopt)

# eigenhand_planner: eigengrasp subspaces and PCA fits, simulated annealing
# after Ingber (1989), the contact-distance and potential-quality energies, planning with closing (thesis ch. 3-5, App. A).
add_library(eigenhand_planner planner/random.cpp planner/eigengrasps.cpp planner/posture_pca.cpp
  planner/annealing.cpp planner/contact_energy.cpp planner/potential_quality.cpp planner/grasp_planner.cpp
  planner/interactive_planner.cpp planner/plan_run.cpp planner/plan_report.cpp)
target_include_directories(eigenhand_planner PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}> $<INSTALL_INTERFACE:include/eigenhand>)
target_link_libraries(eigenhand_planner PUBLIC eigenhand_core eigenhand_geometry eigenhand_sim eigenhand_quality)

# eigenhand_validate: MJCF export (convex pieces of object meshes) and dynamic validation in MuJoCo 2.2.
find_package(mujoco 2.2 REQUIRED CONFIG)
add_library(eigenhand_validate validate/convex_decomposition.cpp validate/mjcf_export.cpp validate/mujoco_rollout.cpp
  validate/placement.cpp validate/weight_loads.cpp validate/validation_table.cpp validate/validation_report.cpp
  validate/single_validation.cpp validate/single_validation_report.cpp)
target_include_directories(eigenhand_validate PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}> $<INSTALL_INTERFACE:include/eigenhand>)
target_link_libraries(eigenhand_validate PUBLIC eigenhand_sim eigenhand_geometry eigenhand_core mujoco::mujoco PRIVATE Qhull::qhull_r urdfdom::urdfdom_model
  nlohmann_json::nlohmann_json)

# eigenhand_render: world-space scenes of grasps (JSON for viewers) and their SVG pictures.
add_library(eigenhand_render render/scene.cpp render/scene_json.cpp render/svg_view.cpp render/svg_canvas.cpp
  render/svg_painter.cpp render/svg_legend.cpp render/svg_grasp.cpp render/svg_sheet.cpp render/picture_analysis.cpp
  render/simulate_json.cpp render/trace_csv.cpp render/external_tools.cpp render/pool_scene.cpp render/plan_csv.cpp)
target_include_directories(eigenhand_render PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}> $<INSTALL_INTERFACE:include/eigenhand>)
target_link_libraries(eigenhand_render PUBLIC eigenhand_core eigenhand_blocks eigenhand_analysis eigenhand_quality PRIVATE nlohmann_json::nlohmann_json)

# eigenhand_view: `eigenhand view`'s scene of a closing and its page (scene check, template + three.js -> one
# HTML file); a pool's scene is eigenhand_render's.
add_library(eigenhand_view render/view_page.cpp render/scene_check.cpp render/closing_scene.cpp)
target_include_directories(eigenhand_view PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}> $<INSTALL_INTERFACE:include/eigenhand>)
target_link_libraries(eigenhand_view PUBLIC eigenhand_io eigenhand_render PRIVATE nlohmann_json::nlohmann_json)

# One target per module, also as eigenhand::<module> (the names an installed
# package exports, cmake/install.cmake), and eigenhand::eigenhand for all.
set(EIGENHAND_LIBRARIES eigenhand_io eigenhand_mesh eigenhand_solvers eigenhand_core eigenhand_blocks eigenhand_analysis eigenhand_design
    eigenhand_quality eigenhand_geometry eigenhand_sim eigenhand_sweep eigenhand_planner eigenhand_validate eigenhand_render
    eigenhand_view eigenhand_stiffness PARENT_SCOPE)
foreach(t io mesh solvers core blocks analysis design quality geometry sim sweep planner validate render view stiffness)
  set_target_properties(eigenhand_${t} PROPERTIES EXPORT_NAME ${t})
  add_library(eigenhand::${t} ALIAS eigenhand_${t})
endforeach()
add_library(eigenhand_all INTERFACE)
target_link_libraries(eigenhand_all INTERFACE eigenhand_io eigenhand_mesh eigenhand_solvers eigenhand_core eigenhand_blocks eigenhand_analysis
  eigenhand_design eigenhand_quality eigenhand_geometry eigenhand_sim eigenhand_sweep eigenhand_planner eigenhand_validate
  eigenhand_render eigenhand_view eigenhand_stiffness)
set_target_properties(eigenhand_all PROPERTIES EXPORT_NAME eigenhand)
add_library(eigenhand::eigenhand ALIAS eigenhand_all)
