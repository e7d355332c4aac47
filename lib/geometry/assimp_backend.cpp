// Every call into assimp (see assimp_backend.hpp). Compiled twice: into the
// library eigenhand_assimp_linked, and into the module the CLI loads
// (cmake/backends.cmake); the table is found under the C name
// eigenhand_assimp_backend in both.
#include "lib/geometry/assimp_backend.hpp"

#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <assimp/Importer.hpp>

namespace eigenhand::geometry {
namespace {

bool import(const std::string& path, ImportedMeshes* out, std::string* error) {
  Assimp::Importer importer;
  // No post-processing but ValidateDataStructure, which turns a malformed
  // scene (a face with no indices, an index past the vertices) into an error.
  // assimp's Triangulate step aborts the process on some malformed files
  // (ai_assert "numOut != pMesh->mNumFaces", found by tests/fuzz/fuzz_mesh),
  // so the caller splits polygons itself.
  const aiScene* scene = importer.ReadFile(path, aiProcess_ValidateDataStructure);
  if (!scene) {
    *error = importer.GetErrorString();
    return false;
  }
  out->parts.assign(scene->mNumMeshes, {});
  for (unsigned mi = 0; mi < scene->mNumMeshes; ++mi) {
    const aiMesh* am = scene->mMeshes[mi];
    ImportedMeshes::Part& part = out->parts[mi];
    part.xyz.reserve(3 * std::size_t{am->mNumVertices});
    for (unsigned v = 0; v < am->mNumVertices; ++v) part.xyz.insert(part.xyz.end(), {am->mVertices[v].x, am->mVertices[v].y, am->mVertices[v].z});
    part.face_sizes.reserve(am->mNumFaces);
    for (unsigned f = 0; f < am->mNumFaces; ++f) {
      const aiFace& face = am->mFaces[f];
      part.face_sizes.push_back(face.mNumIndices);
      part.corners.insert(part.corners.end(), face.mIndices, face.mIndices + face.mNumIndices);
    }
  }
  return true;
}

const AssimpBackend kTable{import};
}  // namespace

#ifndef EIGENHAND_BACKEND_MODULE
// Linked in: the table itself. (The CLI defines assimp_backend() as the loaded
// module's table instead, tools/eigenhand/backend_modules.cpp.)
const AssimpBackend& assimp_backend() { return kTable; }
#endif

}  // namespace eigenhand::geometry

extern "C" __attribute__((visibility("default"))) const eigenhand::geometry::AssimpBackend* eigenhand_assimp_backend() { return &eigenhand::geometry::kTable; }
