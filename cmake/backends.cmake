# Backends: every call into FCL, assimp, Ipopt and CHOLMOD sits in one source
# file per library (lib/geometry/fcl_backend.cpp,
# lib/geometry/assimp_backend.cpp, solvers/ipopt_backend.cpp,
# solvers/cholmod_backend.cpp), reached through a table of functions. Each file
# is compiled twice:
#   - eigenhand_<name>_linked, a static library that every program linking
#     eigenhand's libraries gets (the installed package, the Python module,
#     the tests): the table is linked in;
#   - eigenhand_<name>, a module beside the eigenhand binary (and installed
#     in lib/eigenhand) that the CLI loads the first time a command needs it
#     (tools/eigenhand/backend_modules.cpp): a command that never reads an
#     OFF/STL mesh, asks FCL for a distance, runs Ipopt or a sparse design
#     system does not load those libraries (about 16 ms of each start on the
#     2-core reference machine, docs/speed-targets.md).
# The library that uses a backend links it as
#   eigenhand_backend_link(eigenhand_X NAME)
# which links eigenhand_NAME_linked into every program except those whose
# EIGENHAND_BACKEND_MODULES property is ON (the CLI).
function(eigenhand_backend name)
  cmake_parse_arguments(B "" "SOURCE" "LIBS;INCLUDES" ${ARGN})
  add_library(eigenhand_${name}_linked STATIC ${B_SOURCE})
  target_include_directories(eigenhand_${name}_linked PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}> $<INSTALL_INTERFACE:include/eigenhand>)
  target_include_directories(eigenhand_${name}_linked PRIVATE ${B_INCLUDES})
  target_link_libraries(eigenhand_${name}_linked PUBLIC Eigen3::Eigen PRIVATE ${B_LIBS})
  set_target_properties(eigenhand_${name}_linked PROPERTIES EXPORT_NAME ${name}_linked)
  add_library(eigenhand::${name}_linked ALIAS eigenhand_${name}_linked)
  add_library(eigenhand_${name} MODULE ${B_SOURCE})
  target_compile_definitions(eigenhand_${name} PRIVATE EIGENHAND_BACKEND_MODULE)
  target_include_directories(eigenhand_${name} PRIVATE ${PROJECT_SOURCE_DIR} ${B_INCLUDES})
  target_link_libraries(eigenhand_${name} PRIVATE Eigen3::Eigen ${B_LIBS})
  # Only the table's C name is exported (the sources mark it visible).
  set_target_properties(eigenhand_${name} PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}
                        CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
  set_property(GLOBAL APPEND PROPERTY EIGENHAND_BACKENDS ${name})
endfunction()

# (An installed package's programs always link the backends in.)
function(eigenhand_backend_link target name)
  target_link_libraries(${target} INTERFACE
    "$<BUILD_INTERFACE:$<$<NOT:$<BOOL:$<TARGET_PROPERTY:EIGENHAND_BACKEND_MODULES>>>:eigenhand_${name}_linked>>"
    "$<INSTALL_INTERFACE:eigenhand::${name}_linked>")
endfunction()
