# `cmake --install`: the libraries and their headers as the CMake package
# eigenhand (cmake/eigenhandConfig.cmake.in), the CLI, its modules (MPI and
# the backends, cmake/backends.cmake) in lib/eigenhand, and
# the shipped data (designs, pools, objects, examples, scripts) under
# share/eigenhand, where the CLI finds them at run time
# (tools/eigenhand/install_paths.hpp). In the build tree the CLI finds the
# data through build/share/eigenhand, a link to the source tree.
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

set(EIGENHAND_INSTALL_CMAKEDIR ${CMAKE_INSTALL_LIBDIR}/cmake/eigenhand)
set(EIGENHAND_INSTALL_DATADIR ${CMAKE_INSTALL_DATADIR}/eigenhand)

get_property(EIGENHAND_BACKENDS GLOBAL PROPERTY EIGENHAND_BACKENDS)
set(EIGENHAND_BACKENDS_LINKED "")
set(EIGENHAND_BACKEND_MODULES "")
foreach(b ${EIGENHAND_BACKENDS})
  list(APPEND EIGENHAND_BACKENDS_LINKED eigenhand_${b}_linked)
  list(APPEND EIGENHAND_BACKEND_MODULES eigenhand_${b})
endforeach()
install(TARGETS ${EIGENHAND_LIBRARIES} ${EIGENHAND_BACKENDS_LINKED} eigenhand_all EXPORT eigenhandTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY lib solvers DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/eigenhand FILES_MATCHING PATTERN "*.hpp")
install(EXPORT eigenhandTargets NAMESPACE eigenhand:: DESTINATION ${EIGENHAND_INSTALL_CMAKEDIR})
configure_package_config_file(cmake/eigenhandConfig.cmake.in ${CMAKE_BINARY_DIR}/eigenhandConfig.cmake
                              INSTALL_DESTINATION ${EIGENHAND_INSTALL_CMAKEDIR} PATH_VARS EIGENHAND_INSTALL_DATADIR)
write_basic_package_version_file(${CMAKE_BINARY_DIR}/eigenhandConfigVersion.cmake VERSION ${PROJECT_VERSION}
                                 COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_BINARY_DIR}/eigenhandConfig.cmake ${CMAKE_BINARY_DIR}/eigenhandConfigVersion.cmake
        DESTINATION ${EIGENHAND_INSTALL_CMAKEDIR})

install(TARGETS eigenhand RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(TARGETS ${EIGENHAND_BACKEND_MODULES} LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}/eigenhand)
if(TARGET eigenhand_mpi)
  install(TARGETS eigenhand_mpi LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}/eigenhand)
endif()
install(DIRECTORY designs pools examples DESTINATION ${EIGENHAND_INSTALL_DATADIR})
install(DIRECTORY tools/ DESTINATION ${EIGENHAND_INSTALL_DATADIR}/tools USE_SOURCE_PERMISSIONS
        PATTERN "eigenhand" EXCLUDE PATTERN "ci" EXCLUDE PATTERN "CMakeLists.txt" EXCLUDE PATTERN "__pycache__" EXCLUDE)

file(MAKE_DIRECTORY ${CMAKE_BINARY_DIR}/share)
if(NOT EXISTS ${CMAKE_BINARY_DIR}/share/eigenhand)
  file(CREATE_LINK ${PROJECT_SOURCE_DIR} ${CMAKE_BINARY_DIR}/share/eigenhand SYMBOLIC)
endif()
