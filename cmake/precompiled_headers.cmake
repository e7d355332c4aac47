# The standard and Eigen headers nearly every file of the library includes,
# parsed once into a precompiled header that every library module reuses
# (eigenhand_module in lib/CMakeLists.txt, eigenhand_solvers). Parsing them
# took 1.3-1.6 s of each file's 4-10 s compile (clang 14, -fsyntax-only on a
# file of just these includes), about a sixth of the library's compile in
# each tree (tools/ci/README.md). Only system headers go in: a change to our
# own headers never rebuilds the PCH. EIGENHAND_PCH=OFF compiles every file
# on its own includes (what an installed header's user sees).
option(EIGENHAND_PCH "Precompile the standard and Eigen headers the library's files share" ON)
if(EIGENHAND_PCH)
  # The target that compiles the header once (CMake needs one source in it).
  add_library(eigenhand_pch OBJECT ${CMAKE_CURRENT_LIST_DIR}/precompiled_headers.cpp)
  target_link_libraries(eigenhand_pch PRIVATE Eigen3::Eigen)
  target_precompile_headers(eigenhand_pch PRIVATE
    <algorithm> <array> <chrono> <cmath> <cstdint> <cstdio> <cstdlib> <filesystem> <fstream> <functional> <limits>
    <map> <memory> <mutex> <optional> <set> <sstream> <stdexcept> <string> <utility> <vector>
    <Eigen/Core> <Eigen/Dense> <Eigen/Geometry>)
  # Without clang's timestamps in the header, ccache can cache the files that
  # use it (with CCACHE_SLOPPINESS=pch_defines,time_macros; docs/building.md).
  if(CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    target_compile_options(eigenhand_pch PRIVATE "SHELL:-Xclang -fno-pch-timestamp")
  endif()
endif()

# `target` reuses the library's precompiled header (when EIGENHAND_PCH).
function(eigenhand_precompiled_headers target)
  if(EIGENHAND_PCH)
    target_precompile_headers(${target} REUSE_FROM eigenhand_pch)
  endif()
endfunction()
