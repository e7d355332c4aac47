// Mesh loading (lib/geometry/mesh.hpp) through a temporary file, three targets:
//   fuzz_mesh      OFF and STL (assimp), the first byte picks (byte % 2), the rest is the file;
//   fuzz_obj       OBJ (eigenhand's own reader, obj_reader.hpp), the whole input is the file;
//   fuzz_mesh_ply  PLY (assimp), the whole input is the file, built without ASan:
//                  assimp's PLY importer allocates and fills a 16 MB stream buffer per
//                  file, which under ASan's allocator costs 10-75 ms per input (page
//                  faults on fresh mappings). There UBSan, Eigen's bounds asserts and
//                  libFuzzer's crash, hang and memory checks stay on; the code after
//                  assimp is the same as in fuzz_mesh.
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
