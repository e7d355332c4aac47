// Mesh loading (lib/geometry/mesh.hpp) through a temporary file, three targets,
// all under ASan + UBSan:
//   fuzz_mesh  OFF and STL (assimp), the first byte picks (byte % 2), the rest is the file;
//   fuzz_obj   OBJ (eigenhand's own reader, obj_reader.hpp), the whole input is the file;
//   fuzz_ply   PLY (eigenhand's own reader, ply_reader.hpp), the whole input is the file.
#include <cmath>
#include <cstdint>

#include "lib/geometry/mesh.hpp"
#include "lib/io/input_error.hpp"
#include "tests/fuzz/fuzz_support.hpp"

using namespace eigenhand;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
#if defined(EIGENHAND_FUZZ_OBJ)
  const std::string file = fuzz::Scratch::get().write("mesh.obj", data, size);
#elif defined(EIGENHAND_FUZZ_PLY)
  const std::string file = fuzz::Scratch::get().write("mesh.ply", data, size);
#else
  if (size < 1) return 0;
  static const char* const ext[] = {".off", ".stl"};
  const std::string file = fuzz::Scratch::get().write(std::string("mesh") + ext[data[0] % 2], data + 1, size - 1);
#endif
  try {
    const geometry::Mesh mesh = geometry::load_mesh(file);
    EIGENHAND_FUZZ_CHECK(mesh.triangle_count() > 0);
    EIGENHAND_FUZZ_CHECK(mesh.vertices.allFinite());
    EIGENHAND_FUZZ_CHECK(mesh.normals.rows() == mesh.vertices.rows());
    EIGENHAND_FUZZ_CHECK(mesh.triangles.minCoeff() >= 0 && mesh.triangles.maxCoeff() < mesh.vertex_count());
    for (int t = 0; t < mesh.triangle_count(); ++t)  // the weld dropped every collapsed triangle
      EIGENHAND_FUZZ_CHECK(mesh.triangles(t, 0) != mesh.triangles(t, 1) && mesh.triangles(t, 1) != mesh.triangles(t, 2) &&
                           mesh.triangles(t, 0) != mesh.triangles(t, 2));
  } catch (const io::InputError&) {
  }
  return 0;
}
