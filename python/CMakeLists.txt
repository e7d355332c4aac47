# The Python module `eigenhand` (docs/python.md): the extension _eigenhand
# (pybind11, one binding file per library module) and the package around it
# (__init__.py, the hand-written stubs __init__.pyi, py.typed). The build tree
# holds the package as build/python/eigenhand, so that
#   PYTHONPATH=build/python /usr/bin/python3 -c "import eigenhand"
# works without installing; `cmake --install` puts it into the interpreter's
# site folder under the prefix (EIGENHAND_PYTHON_INSTALL_DIR).
set(EIGENHAND_PYTHON_PACKAGE_DIR ${CMAKE_BINARY_DIR}/python/eigenhand)

pybind11_add_module(_eigenhand MODULE NO_EXTRAS
  src/module.cpp
  src/convert.cpp
  src/bind_model.cpp
  src/bind_pool.cpp
  src/bind_analysis.cpp
  src/bind_quality.cpp
  src/bind_contact.cpp
  src/bind_design.cpp
  src/bind_stiffness.cpp
  src/bind_sim.cpp
  src/bind_sweep.cpp
  src/bind_planner.cpp
  src/bind_validate.cpp
)
target_include_directories(_eigenhand PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(_eigenhand PRIVATE eigenhand_analysis eigenhand_design eigenhand_quality eigenhand_stiffness eigenhand_sim eigenhand_sweep
  eigenhand_planner eigenhand_validate eigenhand_geometry eigenhand_pool eigenhand_io)
set_target_properties(_eigenhand PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${EIGENHAND_PYTHON_PACKAGE_DIR})
if(EIGENHAND_UNITY_BUILD)
  # The binding files parse and instantiate the same pybind11, Eigen and
  # library headers: the 13 files compiled as one took 58 CPU s against 167 s
  # apart (clang 14 -O3, on a loaded machine). Two batches, so that the two
  # cores share them.
  set_target_properties(_eigenhand PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 7)
endif()

# The pure-Python files beside the extension, copied whenever they change.
set(EIGENHAND_PYTHON_FILES __init__.py __init__.pyi py.typed)
set(copied)
foreach(f ${EIGENHAND_PYTHON_FILES})
  add_custom_command(OUTPUT ${EIGENHAND_PYTHON_PACKAGE_DIR}/${f}
                     COMMAND ${CMAKE_COMMAND} -E copy ${CMAKE_CURRENT_SOURCE_DIR}/eigenhand/${f} ${EIGENHAND_PYTHON_PACKAGE_DIR}/${f}
                     DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/eigenhand/${f})
  list(APPEND copied ${EIGENHAND_PYTHON_PACKAGE_DIR}/${f})
endforeach()
add_custom_target(eigenhand_python_files ALL DEPENDS ${copied})
add_dependencies(_eigenhand eigenhand_python_files)

# Install: Python3_SITEARCH made relative to the interpreter's prefix
# (Debian's /usr/bin/python3: lib/python3.11/dist-packages under /usr/local),
# else lib/python3/dist-packages (Debian's own folder for packages).
set(site "${Python3_SITEARCH}")
if(site MATCHES "^/usr/local/(.+)$" OR site MATCHES "^/usr/(.+)$")
  set(site "${CMAKE_MATCH_1}")
else()
  set(site lib/python3/dist-packages)
endif()
set(EIGENHAND_PYTHON_INSTALL_DIR "${site}" CACHE STRING "Where `cmake --install` puts the Python package, relative to the prefix")
install(TARGETS _eigenhand LIBRARY DESTINATION ${EIGENHAND_PYTHON_INSTALL_DIR}/eigenhand)
foreach(f ${EIGENHAND_PYTHON_FILES})
  install(FILES eigenhand/${f} DESTINATION ${EIGENHAND_PYTHON_INSTALL_DIR}/eigenhand)
endforeach()
