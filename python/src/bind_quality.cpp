// eigenhand.quality: grasp wrench space epsilon and volume of every grasp of
// a pool (lib/quality, thesis §2.1.3), as `eigenhand quality` computes them.
#include <pybind11/eigen.h>
#include <pybind11/stl.h>

#include <map>

#include "lib/quality/quality_report.hpp"
#include "python/src/bindings.hpp"
#include "python/src/convert.hpp"

namespace py = pybind11;

namespace eigenhand::python {
namespace {

struct QualityResult {
  DesignPtr design;
  PoolPtr pool;
  double threshold = 0.05;
  std::vector<quality::GwsQuality> q;
  Eigen::VectorXd epsilon, volume;
  Eigen::VectorXi facets, status_code;
  std::vector<std::string> status;
  std::map<std::string, int> counts;
};

std::string quality_json_text(const QualityResult& r) {
  quality::QualityReportContext c{r.design->name, r.design->design_file, r.pool->pool.file, r.threshold};
  return quality::render_quality_json(c, *r.design, r.pool->pool, r.q);
}

QualityResult quality_of(const DesignPtr& design, const PoolPtr& pool, double threshold) {
  check_pool_design(*design, *pool);
  QualityResult r{design, pool, threshold, {}, {}, {}, {}, {}, {}, {}};
  {
    py::gil_scoped_release unlocked;
    r.q = quality::pool_quality(*design, pool->pool);
  }
  const std::size_t g = r.q.size();
  r.epsilon.resize(g);
  r.volume.resize(g);
  r.facets.resize(g);
  r.status_code.resize(g);
  for (const char* name : {"ok", "not_form_closed", "degenerate", "error"}) r.counts[name] = 0;
  for (std::size_t i = 0; i < g; ++i) {
    r.epsilon[i] = r.q[i].epsilon;
    r.volume[i] = r.q[i].volume;
    r.facets[i] = r.q[i].facets;
    r.status_code[i] = static_cast<int>(r.q[i].status);
    r.status.push_back(quality::to_string(r.q[i].status));
    r.counts[r.status.back()]++;
  }
  return r;
}

}  // namespace

void bind_quality(py::module_& m) {
  py::class_<QualityResult>(m, "QualityResult", "GWS quality of every grasp of a pool, in pool order.")
      .def_property_readonly("ids", [](const QualityResult& r) { return py::cast(r.pool).attr("ids"); })
      .def_readonly("epsilon", &QualityResult::epsilon,
                    "(grasps,) float64: radius of the largest origin-centred ball in the norm-1 GWS, per newton of normal force")
      .def_readonly("volume", &QualityResult::volume, "(grasps,) float64: 6-D hull volume (scaled wrench coordinates)")
      .def_readonly("facets", &QualityResult::facets, "(grasps,) int32: hull facets")
      .def_readonly("status", &QualityResult::status, "per grasp: ok, not_form_closed, degenerate or error")
      .def_readonly("status_code", &QualityResult::status_code, "(grasps,) int32: 0 ok, 1 not_form_closed, 2 degenerate, 3 error")
      .def_readonly("threshold", &QualityResult::threshold)
      .def_readonly("counts", &QualityResult::counts, "grasps per status")
      .def_property_readonly("at_least_threshold", [](const QualityResult& r) { return quality::count_at_least(r.q, r.threshold); },
                             "grasps with epsilon >= threshold")
      .def("__len__", [](const QualityResult& r) { return r.q.size(); })
      .def("to_json", &quality_json_text, "the JSON text `eigenhand quality --json` writes")
      .def("to_csv", [](const QualityResult& r) { return quality::render_quality_csv(*r.design, r.pool->pool, r.q); },
           "the CSV text `eigenhand quality --csv` writes")
      .def("to_dict", [](const QualityResult& r) { return json_dict(quality_json_text(r)); })
      .def("__repr__", [](const QualityResult& r) {
        return "<eigenhand.QualityResult " + std::to_string(r.q.size()) + " grasps: form-closed " +
               std::to_string(r.counts.at("ok")) + ", epsilon >= " + py::repr(py::float_(r.threshold)).cast<std::string>() +
               ": " + std::to_string(quality::count_at_least(r.q, r.threshold)) + ">";
      });

  m.def("quality", &quality_of, py::arg("design"), py::arg("pool"), py::arg("threshold") = 0.05,
        "GWS epsilon and volume of every grasp (as `eigenhand quality`); threshold: the epsilon counted in\n"
        "at_least_threshold (the thesis prunes below 0.05). The GIL is released while it runs.");
}

}  // namespace eigenhand::python
