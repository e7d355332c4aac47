// The object a closing runs on, read from a mesh file: loaded, scaled to
// metres, and refused when it bounds no solid the right way round.
#pragma once

#include <functional>
#include <string>

#include "lib/geometry/mesh.hpp"

namespace eigenhand::sim {

struct ObjectMeshOptions {
  bool allow_open = false;  // an open or inside-out mesh: a warning, not an error
  double scale = 1.0;       // metres per mesh unit
  std::function<void(const std::string&)> warn;  // one line, "PATH: object mesh: ..."; may be empty
};

// Loads `path` (io::InputError naming the file, and the line where the
// format has one), multiplies its coordinates by `scale`, and refuses a mesh
// whose bounding box has no volume, and one that is open or wound inside
// out (lib/geometry/mesh_closure.hpp) unless `allow_open`, which reports the
// problem through `warn` instead.
geometry::Mesh load_object_mesh(const std::string& path, const ObjectMeshOptions& o);

}  // namespace eigenhand::sim
