// eigenhand.sweep: a design-parameter grid sweep over candidate grasps
// (thesis §6.4.1, lib/sweep/run_sweep), its table as a dict of arrays.
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include "lib/model/design_loader.hpp"
#include "lib/sweep/sweep.hpp"
#include "lib/sweep/sweep_report.hpp"
#include "lib/sweep/sweep_spec.hpp"
#include "python/src/bindings.hpp"
#include "python/src/convert.hpp"

namespace py = pybind11;

namespace eigenhand::python {
namespace {

struct SweepResult {
  sweep::SweepSpec spec;
  std::vector<sweep::CellResult> cells;
  sweep::SweepSummary summary;
};

// One row per cell and object: cell, each grid parameter, object, counts,
// normalized stable count, ok, message.
py::dict table(const SweepResult& r) {
  const auto& sp = r.spec;
  std::vector<int> cell, candidates, touched, stable, failures;
  std::vector<std::vector<double>> values(sp.axes.size());
  std::vector<std::string> object, message;
  std::vector<double> normalized;
  std::vector<bool> ok;
  for (std::size_t c = 0; c < r.cells.size(); ++c) {
    const auto& e = r.cells[c];
    for (std::size_t o = 0; o < sp.objects.size(); ++o) {
      cell.push_back(e.cell);
      for (std::size_t a = 0; a < sp.axes.size(); ++a) values[a].push_back(e.values[a]);
      object.push_back(sp.objects[o].name);
      const sweep::ObjectCounts k = o < e.objects.size() ? e.objects[o] : sweep::ObjectCounts{};
      candidates.push_back(k.candidates);
      touched.push_back(k.touched);
      stable.push_back(k.stable);
      failures.push_back(k.solver_failures);
      normalized.push_back(r.summary.normalized[c][o]);
      ok.push_back(e.ok);
      message.push_back(e.message);
    }
  }
  py::dict d;
  d["cell"] = py::array(py::cast(cell));
  for (std::size_t a = 0; a < sp.axes.size(); ++a) d[py::str(sp.axes[a].parameter)] = py::array(py::cast(values[a]));
  d["object"] = object;
  d["candidates"] = py::array(py::cast(candidates));
  d["touched"] = py::array(py::cast(touched));
  d["stable"] = py::array(py::cast(stable));
  d["solver_failures"] = py::array(py::cast(failures));
  d["normalized"] = py::array(py::cast(normalized));
  d["ok"] = py::array(py::cast(ok));
  d["message"] = message;
  return d;
}

SweepResult run(const py::object& spec_path, const py::object& threads, bool allow_open, const std::vector<std::string>& package_path) {
  const std::string file = path_argument(spec_path);
  const int n = thread_count(threads);
  sweep::SweepSpec spec;
  {
    py::gil_scoped_release unlocked;
    spec = sweep::load_sweep_spec(file);
    spec.package_path = package_path;
    spec.candidates.threads = n;
    model::DesignSettings ds;
    ds.package_path = package_path;
    sweep::check_grid_against_design(spec, model::load_design(spec.design, {}, ds));
  }
  std::vector<geometry::Mesh> meshes;
  for (const auto& ob : spec.objects) meshes.push_back(mesh_argument(py::str(ob.mesh), allow_open, ob.scale));
  py::gil_scoped_release unlocked;
  sweep::SweepSettings st;
  st.threads = n;
  SweepResult r{spec, sweep::run_sweep(spec, meshes, st).cells, {}};
  r.summary = sweep::summarize(r.spec, r.cells);
  return r;
}

}  // namespace

void bind_sweep(py::module_& m) {
  py::class_<SweepResult>(m, "SweepResult", "Every cell of a sweep's grid: stable candidate grasps per object.")
      .def_property_readonly("table", &table,
                             "dict of arrays, one row per cell and object: cell, each grid parameter, object, candidates, touched, "
                             "stable, solver_failures, normalized (stable / the object's best cell), ok, message; "
                             "pandas.DataFrame(result.table) makes a frame of it")
      .def_property_readonly("parameters", [](const SweepResult& r) {
        std::vector<std::string> v;
        for (const auto& a : r.spec.axes) v.push_back(a.parameter);
        return v;
      })
      .def_property_readonly("average", [](const SweepResult& r) { return py::array(py::cast(r.summary.average)); },
                             "(cells,) float64: mean normalized stable count over the objects (NaN for failed cells)")
      .def_property_readonly("best", [](const SweepResult& r) { return r.summary.best; }, "the cell with the largest average (-1: none)")
      .def_property_readonly("failed", [](const SweepResult& r) { return r.summary.failed; })
      .def("to_csv", [](const SweepResult& r) { return sweep::sweep_csv(r.spec, r.cells, r.summary); }, "the sweep CSV `eigenhand sweep` writes")
      .def("to_json", [](const SweepResult& r) { return sweep::sweep_json(r.spec, r.cells, r.summary); })
      .def("to_dict", [](const SweepResult& r) { return json_dict(sweep::sweep_json(r.spec, r.cells, r.summary)); })
      .def("__repr__", [](const SweepResult& r) {
        return "<eigenhand.SweepResult " + std::to_string(r.cells.size()) + " cells x " + std::to_string(r.spec.objects.size()) +
               " objects, best cell " + std::to_string(r.summary.best) + ", failed " + std::to_string(r.summary.failed) + ">";
      });

  m.def("sweep", &run, py::arg("spec"), py::arg("threads") = py::none(), py::arg("allow_open") = false,
        py::arg("package_path") = std::vector<std::string>{},
        "Runs the grid of an eigenhand-sweep/1 spec (as `eigenhand sweep --no-search`, without checkpoints or files).\n"
        "The GIL is released while it runs.");
}

}  // namespace eigenhand::python
