#include "python/src/convert.hpp"

#include <pybind11/eigen.h>
#include <pybind11/numpy.h>

#include <stdexcept>
#include <thread>

#include "lib/geometry/mesh_closure.hpp"
#include "lib/io/input_error.hpp"

namespace py = pybind11;

namespace eigenhand::python {

void check_pool_design(const model::HandModel& design, const PoolHolder& pool) {
  const model::HandModel& d = *pool.design;
  if (&d == &design) return;
  if (d.design_file != design.design_file || d.links.size() != design.links.size() || d.dofs() != design.dofs())
    throw std::invalid_argument("the pool was made for design " + d.name + " (" + d.design_file + "), not for " +
                                design.name + " (" + design.design_file + "): pass the design it was loaded with");
}

int thread_count(const py::object& threads) {
  const int n = threads.is_none() ? 0 : threads.cast<int>();
  if (n < 0 || n > 1024) throw std::invalid_argument("threads: " + std::to_string(n) + " is outside [0, 1024] (0: every core)");
  return n == 0 ? static_cast<int>(std::max(1u, std::thread::hardware_concurrency())) : n;
}

py::object json_dict(const std::string& text) { return py::module_::import("json").attr("loads")(text); }

std::string path_argument(const py::handle& path) {
  return py::str(py::module_::import("os").attr("fspath")(path)).cast<std::string>();
}

geometry::Mesh mesh_argument(const py::object& mesh, bool allow_open, double scale) {
  if (!(scale > 0)) throw std::invalid_argument("scale: " + std::to_string(scale) + " must be positive (metres per mesh unit)");
  if (py::isinstance<py::tuple>(mesh) || py::isinstance<py::list>(mesh)) {
    const auto items = mesh.cast<py::sequence>();
    if (items.size() != 2) throw std::invalid_argument("mesh: give a path or a pair (vertices (n,3), faces (m,3))");
    const char kind = py::array::ensure(items[1]) ? py::array::ensure(items[1]).dtype().kind() : 'O';
    if (kind != 'i' && kind != 'u') throw std::invalid_argument("mesh: faces must be an integer array (m, 3) of vertex indices");
    const auto v = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(items[0]);
    const auto f = py::array_t<long long, py::array::c_style | py::array::forcecast>::ensure(items[1]);
    if (!v || v.ndim() != 2 || v.shape(1) != 3) throw std::invalid_argument("mesh: vertices must be an (n, 3) float array");
    if (!f || f.ndim() != 2 || f.shape(1) != 3) throw std::invalid_argument("mesh: faces must be an (m, 3) int array");
    const long n = static_cast<long>(v.shape(0)), t = static_cast<long>(f.shape(0));
    if (n < 4 || t < 4) throw std::invalid_argument("mesh: a solid needs at least 4 vertices and 4 faces");
    Eigen::MatrixX3d vertices(n, 3);
    Eigen::MatrixX3i faces(t, 3);
    const auto va = v.unchecked<2>();
    const auto fa = f.unchecked<2>();
    for (long i = 0; i < n; ++i)
      for (int k = 0; k < 3; ++k) {
        if (!std::isfinite(va(i, k))) throw std::invalid_argument("mesh: vertex " + std::to_string(i) + " is not finite");
        vertices(i, k) = va(i, k) * scale;
      }
    for (long i = 0; i < t; ++i)
      for (int k = 0; k < 3; ++k) {
        if (fa(i, k) < 0 || fa(i, k) >= n)
          throw std::invalid_argument("mesh: face " + std::to_string(i) + " names vertex " + std::to_string(fa(i, k)) +
                                      ", outside [0, " + std::to_string(n) + ")");
        faces(i, k) = static_cast<int>(fa(i, k));
      }
    geometry::Mesh m = geometry::make_mesh(std::move(vertices), std::move(faces));
    const Eigen::Vector3d size = m.vertices.colwise().maxCoeff() - m.vertices.colwise().minCoeff();
    if (!(size.minCoeff() > 0)) throw std::invalid_argument("mesh: the object mesh is flat (its bounding box has no volume)");
    const std::string problem = geometry::closure_problem(geometry::mesh_closure(m));
    if (!problem.empty() && !allow_open)
      throw std::invalid_argument("mesh: " + problem + ": it does not bound a solid the right way round (close and orient it, "
                                  "or pass allow_open=True)");
    return m;
  }
  const std::string path = path_argument(mesh);
  geometry::Mesh m;
  {
    py::gil_scoped_release unlocked;
    m = geometry::load_mesh(path);
  }
  geometry::scale_mesh(m, scale);
  const Eigen::Vector3d size = m.vertices.colwise().maxCoeff() - m.vertices.colwise().minCoeff();
  if (!(size.minCoeff() > 0)) throw io::InputError(path, 0, "the object mesh is flat (its bounding box has no volume)");
  const std::string problem = geometry::closure_problem(geometry::mesh_closure(m));
  if (!problem.empty() && !allow_open)
    throw io::InputError(path, 0, "object mesh: " + problem +
                                      ": it does not bound a solid the right way round (close and orient it, or pass "
                                      "allow_open=True to use it as it is)");
  return m;
}

}  // namespace eigenhand::python
