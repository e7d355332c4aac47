// The calls into assimp (OFF and STL meshes), reached through one table of
// functions: in a program linked with eigenhand's libraries the table is
// assimp's own code (lib/geometry/assimp_backend.cpp, linked in); the
// eigenhand CLI loads that code as a module the first time it reads such a
// mesh instead (cmake/backends.cmake), so that a command that never does so does not
// pay for loading assimp and its importers' libraries (about 4 ms of each
// start on the 2-core reference machine: docs/benchmarks.md).
// load_mesh_with_assimp (mesh.hpp) is the interface.
#pragma once

#include <string>
#include <vector>

namespace eigenhand::geometry {

// A file's meshes as assimp's importer gives them (no post-processing but its
// data-structure validation), in scene order.
struct ImportedMeshes {
  struct Part {
    std::vector<float> xyz;            // 3 per vertex
    std::vector<unsigned> face_sizes;  // corners per face
    std::vector<unsigned> corners;     // the faces' vertex indices, face after face (not checked against the vertices)
  };
  std::vector<Part> parts;
};

struct AssimpBackend {
  // False with assimp's message in *error when it cannot read the file.
  bool (*import)(const std::string& path, ImportedMeshes* out, std::string* error);
};

// The table (linked in, or loaded on the first call: see above). Throws
// std::runtime_error when it is to be loaded and cannot be.
const AssimpBackend& assimp_backend();

}  // namespace eigenhand::geometry
