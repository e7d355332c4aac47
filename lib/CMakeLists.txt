# One static library per folder of lib/, named eigenhand_<folder> and also
# eigenhand::<folder> (the names an installed package exports,
# cmake/install.cmake); eigenhand::eigenhand links them all. Each links only
# the folders below it (docs/building.md draws the order):
#   io, parallel, solvers  <-  geometry  <-  model  <-  contact  <-  pool  <-  blocks
#   <-  analysis, quality  <-  design, stiffness  <-  sim  <-  render, sweep, planner, validate
function(eigenhand_module name)
  cmake_parse_arguments(M "" "" "SOURCES;PUBLIC;PRIVATE" ${ARGN})
  add_library(eigenhand_${name} ${M_SOURCES})
  target_include_directories(eigenhand_${name} PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}> $<INSTALL_INTERFACE:include/eigenhand>)
  target_link_libraries(eigenhand_${name} PUBLIC ${M_PUBLIC} PRIVATE ${M_PRIVATE})
  set_target_properties(eigenhand_${name} PROPERTIES EXPORT_NAME ${name})
  add_library(eigenhand::${name} ALIAS eigenhand_${name})
  eigenhand_precompiled_headers(eigenhand_${name})
endfunction()

find_package(fcl 0.7 REQUIRED CONFIG)
find_package(NLopt 2.7 REQUIRED CONFIG)
find_package(mujoco 2.2 REQUIRED CONFIG)
# TinyXML (zlib licence; liburdfdom-dev depends on it): model/link_shapes.cpp re-reads the URDF's
# <collision> elements, which urdfdom drops silently when it cannot parse them, and
# model/urdf_structure.cpp reads the link-joint tree with its line numbers.
find_path(TINYXML_INCLUDE_DIR tinyxml.h REQUIRED)
find_library(TINYXML_LIBRARY tinyxml REQUIRED)
# FreeType (glyph outlines) and zlib (PNG's compression): render/svg_raster.cpp draws our SVG pictures into PNG
# in the process, without rsvg-convert.
find_package(Freetype REQUIRED)
find_package(ZLIB REQUIRED)

# io: strict YAML reading, CSV fields, XML text for TinyXML, JSON numbers, number text, atomic output files.
eigenhand_module(io SOURCES io/strict_yaml.cpp io/yaml_tree.cpp io/yaml_fast_scanner.cpp io/atomic_file.cpp
  io/output_plan.cpp io/run_cleanup.cpp io/json_numbers.cpp io/xml_text.cpp io/csv_fields.cpp io/pose_text.cpp
  PUBLIC Eigen3::Eigen yaml-cpp)

# parallel: the one thread pool every module shares (parallel_for, exceptions carried to the caller).
eigenhand_module(parallel SOURCES parallel/parallel_for.cpp PUBLIC Threads::Threads)

# geometry: triangle meshes (own OBJ and PLY readers, assimp for OFF/STL), tessellated primitives, oriented
# boxes, the Eigen curvature fit, FCL distance queries, contact patches, a mesh's bounding-box tree.
eigenhand_module(geometry SOURCES geometry/mesh.cpp geometry/primitives.cpp geometry/mesh_closure.cpp
  geometry/oriented_box.cpp geometry/obj_reader.cpp geometry/ply_reader.cpp geometry/curvature_eigen.cpp
  geometry/collision.cpp geometry/contact_patch.cpp geometry/mesh_query.cpp geometry/nearest_point_tree.cpp geometry/box_triangle_distance.cpp
  PUBLIC eigenhand_io Eigen3::Eigen)
# FCL's and assimp's calls: the backends fcl and assimp (cmake/backends.cmake).
eigenhand_backend(fcl SOURCE geometry/fcl_backend.cpp LIBS fcl)
eigenhand_backend(assimp SOURCE geometry/assimp_backend.cpp LIBS assimp::assimp)
eigenhand_backend_link(eigenhand_geometry fcl)
eigenhand_backend_link(eigenhand_geometry assimp)

# CGAL's jet fitting (GPL-3+, heavy to compile): one optional file of lib/geometry in a target of its own,
# so that nothing else links CGAL.
if(EIGENHAND_WITH_CGAL AND TARGET CGAL::CGAL AND TARGET CGAL::Eigen3_support)
  eigenhand_module(curvature_cgal SOURCES geometry/curvature_cgal.cpp PUBLIC eigenhand_geometry
    PRIVATE CGAL::CGAL CGAL::Eigen3_support)
endif()

# model: hand model from URDF and design spec, kinematics, tendons, parameter expressions, link collision meshes.
eigenhand_module(model SOURCES model/linear_expr.cpp model/hand_model.cpp model/design_loader.cpp model/kinematics.cpp
  model/tendon.cpp model/urdf_structure.cpp model/package_path.cpp model/link_shapes.cpp
  PUBLIC eigenhand_geometry eigenhand_io Eigen3::Eigen PRIVATE urdfdom::urdfdom_model ${TINYXML_LIBRARY})
target_include_directories(eigenhand_model PRIVATE ${TINYXML_INCLUDE_DIR})

# contact: wrench samples of point and soft contacts, the soft-finger models, soft contacts fitted to meshes.
eigenhand_module(contact SOURCES contact/wrench_samples.cpp contact/soft_finger.cpp contact/mesh_soft_contacts.cpp
  PUBLIC eigenhand_model eigenhand_geometry)

# pool: the pool format (loader with every check, writer), planar pools from a design's geometry, transposes.
eigenhand_module(pool SOURCES pool/pool_loader.cpp pool/contact_geometry_check.cpp pool/planar_objects.cpp
  pool/planar_builder.cpp pool/planar_outline.cpp pool/transpose.cpp pool/pool_writer.cpp
  PUBLIC eigenhand_contact eigenhand_model eigenhand_geometry eigenhand_io)

# blocks: the per-grasp blocks, all from one builder (contact frames, G, J_c, J_c' D, tendon and spring
# torques, stop columns, the linear actuation B p + a), kinematics once per posture.
eigenhand_module(blocks SOURCES blocks/grasp_blocks.cpp blocks/linear_actuation.cpp PUBLIC eigenhand_pool Eigen3::Eigen)

# analysis: the per-grasp equilibrium QP, its verdicts and reports, form closure, planar pool builds.
eigenhand_module(analysis SOURCES analysis/equilibrium.cpp analysis/pool_analysis.cpp analysis/report.cpp
  analysis/form_closure.cpp analysis/planar_pool_build.cpp
  PUBLIC eigenhand_blocks eigenhand_solvers eigenhand_parallel PRIVATE nlohmann_json::nlohmann_json)

# quality: grasp wrench space epsilon and volume (Qhull), LP form-closure check.
eigenhand_module(quality SOURCES quality/gws.cpp quality/strict_closure.cpp quality/quality_report.cpp
  PUBLIC eigenhand_blocks eigenhand_solvers PRIVATE Qhull::qhull_r nlohmann_json::nlohmann_json)

# design: the global design QP, objectives, specs, the optimize pipeline and its reports.
eigenhand_module(design SOURCES design/design_problem.cpp design/optimize_spec.cpp design/design_writer.cpp
  design/optimize_report.cpp design/design_objectives.cpp design/pool_verdicts.cpp design/optimize_pipeline.cpp
  PUBLIC eigenhand_analysis PRIVATE nlohmann_json::nlohmann_json)

# stiffness: grasp stiffness, compliance, controllable internal forces and manipulability of compliant
# underactuated grasps about their equilibrium (docs/stiffness.md).
eigenhand_module(stiffness SOURCES stiffness/contact_stiffness.cpp stiffness/grasp_stiffness.cpp
  stiffness/stiffness_quality.cpp stiffness/pool_stiffness.cpp stiffness/compliant_equilibrium.cpp
  stiffness/stiffness_report.cpp
  PUBLIC eigenhand_analysis eigenhand_quality PRIVATE nlohmann_json::nlohmann_json)

# sim: quasistatic closing (thesis Algorithm 2), candidate grasps, the simulate and candidates pipelines.
eigenhand_module(sim SOURCES sim/closing.cpp sim/closing_settings.cpp sim/free_equilibrium.cpp sim/candidates.cpp sim/object_mesh.cpp sim/simulate_run.cpp
  sim/simulate_report.cpp sim/candidates_run.cpp sim/candidates_report.cpp
  PUBLIC eigenhand_analysis eigenhand_quality PRIVATE eigenhand_stiffness nlohmann_json::nlohmann_json)

# render: world-space scenes of grasps and their JSON, SVG pictures and contact sheets, the viewer page.
eigenhand_module(render SOURCES render/scene.cpp render/scene_json.cpp render/svg_view.cpp render/svg_canvas.cpp
  render/svg_painter.cpp render/svg_legend.cpp render/svg_grasp.cpp render/svg_sheet.cpp render/picture_analysis.cpp
  render/simulate_json.cpp render/trace_csv.cpp render/external_tools.cpp render/pool_scene.cpp render/plan_csv.cpp
  render/view_page.cpp render/scene_check.cpp render/closing_scene.cpp render/render_run.cpp render/per_grasp_plot.cpp
  render/coverage_raster.cpp render/stroke_outline.cpp render/glyph_outlines.cpp render/png_write.cpp render/svg_raster.cpp
  render/png_maker.cpp
  PUBLIC eigenhand_sim eigenhand_analysis eigenhand_quality PRIVATE nlohmann_json::nlohmann_json Freetype::Freetype ZLIB::ZLIB)
if(EIGENHAND_UNITY_BUILD)
  # render's small writers spend most of their compile parsing the same headers: three groups of them are
  # compiled as one file each. No two files of a group define a file-local name twice (their internal symbols
  # compared with nm; a repeat would be a compile error, or worse, an overload picked from another file); the
  # four files that do share such names (scene_json, scene_check, simulate_json, svg_raster) stay alone.
  set_target_properties(eigenhand_render PROPERTIES UNITY_BUILD ON UNITY_BUILD_MODE GROUP)
  set_source_files_properties(render/svg_view.cpp render/svg_canvas.cpp render/svg_painter.cpp render/svg_legend.cpp
    render/svg_grasp.cpp render/svg_sheet.cpp render/picture_analysis.cpp PROPERTIES UNITY_GROUP render_svg)
  set_source_files_properties(render/trace_csv.cpp render/pool_scene.cpp render/plan_csv.cpp render/view_page.cpp
    render/closing_scene.cpp render/render_run.cpp render/per_grasp_plot.cpp render/scene.cpp PROPERTIES UNITY_GROUP render_scenes)
  set_source_files_properties(render/coverage_raster.cpp render/stroke_outline.cpp render/glyph_outlines.cpp
    render/png_write.cpp render/png_maker.cpp render/external_tools.cpp PROPERTIES UNITY_GROUP render_png)
endif()

# sweep: design-parameter grid sweeps over candidate grasps (thesis §6.4.1), the NLopt search, the pipeline.
eigenhand_module(sweep SOURCES sweep/sweep_spec.cpp sweep/sweep.cpp sweep/sweep_report.cpp sweep/design_search.cpp
  sweep/sweep_run.cpp PUBLIC eigenhand_sim PRIVATE nlohmann_json::nlohmann_json NLopt::nlopt)

# planner: eigengrasp subspaces and PCA fits, simulated annealing after Ingber (1989), the contact-distance and
# potential-quality energies, planning with closing (thesis ch. 3-5, App. A), the plan pipeline.
eigenhand_module(planner SOURCES planner/random.cpp planner/eigengrasps.cpp planner/posture_pca.cpp
  planner/annealing.cpp planner/contact_energy.cpp planner/potential_quality.cpp planner/grasp_planner.cpp
  planner/interactive_planner.cpp planner/plan_run.cpp planner/plan_report.cpp PUBLIC eigenhand_sim)

# validate: MJCF export (convex pieces of object meshes) and dynamic validation in MuJoCo 2.2.
eigenhand_module(validate SOURCES validate/convex_decomposition.cpp validate/mjcf_export.cpp validate/mujoco_rollout.cpp
  validate/placement.cpp validate/weight_loads.cpp validate/validation_table.cpp validate/validation_report.cpp
  validate/single_validation.cpp validate/single_validation_report.cpp
  PUBLIC eigenhand_sim mujoco::mujoco PRIVATE Qhull::qhull_r urdfdom::urdfdom_model nlohmann_json::nlohmann_json)

set(EIGENHAND_MODULES io parallel solvers geometry model contact pool blocks analysis quality design stiffness sim
    render sweep planner validate)
set(EIGENHAND_LIBRARIES "")
foreach(t ${EIGENHAND_MODULES})
  list(APPEND EIGENHAND_LIBRARIES eigenhand_${t})
endforeach()
set(EIGENHAND_LIBRARIES ${EIGENHAND_LIBRARIES} PARENT_SCOPE)
add_library(eigenhand_all INTERFACE)
target_link_libraries(eigenhand_all INTERFACE ${EIGENHAND_LIBRARIES})
set_target_properties(eigenhand_all PROPERTIES EXPORT_NAME eigenhand)
add_library(eigenhand::eigenhand ALIAS eigenhand_all)
