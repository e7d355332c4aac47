// eigenhand.optimize: the global design QP over a pool (thesis §6.4.2,
// lib/design/optimize_pipeline), as `eigenhand optimize` runs it, without
// writing files: the result carries the same params.yaml/.json text.
#include <pybind11/eigen.h>
#include <pybind11/stl.h>

#include <optional>

#include "lib/design/optimize_pipeline.hpp"
#include "lib/design/optimize_report.hpp"
#include "lib/model/design_loader.hpp"
#include "python/src/bindings.hpp"
#include "python/src/convert.hpp"

namespace py = pybind11;

namespace eigenhand::python {
namespace {

struct OptimizeResult {
  design::OptimizeOutcome out;
};

py::object counts_dict(const design::PoolVerdicts& v) {
  if (!v.ran) return py::none();
  py::dict d;
  d["stable"] = v.total.stable;
  d["unbalanced"] = v.total.unbalanced;
  d["slip"] = v.total.slip;
  d["failed"] = v.total.failed;
  return std::move(d);
}

py::dict all_counts(const design::OptimizeOutcome& o) {
  py::dict d;
  const char* designs[2] = {"baseline", "optimized"};
  const char* modes[2] = {"tension_free", "at_actuator_force"};
  for (int k = 0; k < 2; ++k) {
    py::dict per_mode;
    for (int mode = 0; mode < 2; ++mode) per_mode[modes[mode]] = counts_dict(o.verdicts[k][mode]);
    d[designs[k]] = per_mode;
  }
  return d;
}

py::dict named_values(const model::HandModel& m, const std::vector<double>& values) {
  py::dict d;
  for (std::size_t i = 0; i < values.size() && i < m.parameters.size(); ++i) d[py::str(m.parameters[i].name)] = values[i];
  return d;
}

OptimizeResult optimize(const py::object& spec_path, const py::object& threads, const std::optional<std::string>& backend,
                        const std::optional<std::string>& objective, std::optional<bool> transpose, std::optional<bool> strict,
                        std::optional<bool> geometry_check, const std::vector<std::string>& package_path) {
  const std::string file = path_argument(spec_path);
  design::OptimizeSettings settings;
  settings.threads = thread_count(threads);
  if (backend && *backend != "ipm" && *backend != "ipopt") throw std::invalid_argument("backend: expected ipm or ipopt, got '" + *backend + "'");
  std::optional<design::DesignObjective> kind;
  if (objective) {
    kind = design::objective_from_string(*objective);
    if (!kind) throw std::invalid_argument("objective: expected squares, norms or reweighted, got '" + *objective + "'");
  }
  py::gil_scoped_release unlocked;
  design::OptimizeSpec spec = design::load_optimize_spec(file);
  if (backend) spec.backend = *backend == "ipm" ? solvers::Backend::ipm : solvers::Backend::ipopt;
  if (kind) spec.objective = *kind;
  if (transpose) spec.transpose = *transpose;
  if (strict) spec.strict = *strict;
  if (geometry_check) spec.geometry_check = *geometry_check;
  model::DesignSettings ds;
  ds.package_path = package_path;
  const model::HandModel m = model::load_design(spec.design, {}, ds);
  OptimizeResult r{design::optimize(spec, m, settings)};
  // As the CLI does: the design's own warnings lead the result's.
  if (r.out.solved()) r.out.warnings.insert(r.out.warnings.begin(), m.warnings.begin(), m.warnings.end());
  return r;
}

}  // namespace

void bind_design(py::module_& m) {
  py::class_<OptimizeResult>(m, "OptimizeResult",
      "The global design QP's outcome: parameters, objective, per-grasp residuals and stable counts of both designs.")
      .def_property_readonly("status", [](const OptimizeResult& r) { return std::string(solvers::to_string(r.out.solution.solver.status)); },
                             "the solver's status: optimal, or why not")
      .def_property_readonly("solved", [](const OptimizeResult& r) { return r.out.solved(); })
      .def_property_readonly("message", [](const OptimizeResult& r) { return r.out.solution.solver.message; })
      .def_property_readonly("free_parameters", [](const OptimizeResult& r) {
        py::dict d;
        for (std::size_t k = 0; k < r.out.spec.free.size() && static_cast<Eigen::Index>(k) < r.out.solution.p.size(); ++k)
          d[py::str(r.out.model.parameters[r.out.spec.free[k]].name)] = r.out.solution.p[static_cast<Eigen::Index>(k)];
        return d;
      }, "the optimized free parameters: name -> value (SI)")
      .def_property_readonly("parameters", [](const OptimizeResult& r) { return named_values(r.out.model, r.out.optimized_values); },
                             "every parameter of the optimized design: name -> value")
      .def_property_readonly("baseline", [](const OptimizeResult& r) { return named_values(r.out.model, r.out.baseline_values); },
                             "every parameter of the baseline design: name -> value")
      .def_property_readonly("objective", [](const OptimizeResult& r) -> py::object {
        if (!r.out.solved()) return py::none();
        return json_dict(design::render_params_json(r.out))["objective"];
      }, "the optimum's sum of squared joint-torque residuals, (N m)^2 (params.json's objective)")
      .def_property_readonly("counts", [](const OptimizeResult& r) { return all_counts(r.out); },
                             "{baseline|optimized: {tension_free|at_actuator_force: {stable, unbalanced, slip, failed} or None}}")
      .def_property_readonly("ids", [](const OptimizeResult& r) {
        std::vector<std::string> v;
        for (const auto& g : r.out.pool.grasps) v.push_back(g.id);
        return v;
      }, "every grasp of the spec's pools, then the transposes")
      .def_property_readonly("weight", [](const OptimizeResult& r) { return Eigen::Map<const Eigen::VectorXd>(r.out.weight.data(), r.out.weight.size()); },
                             py::return_value_policy::copy, "(grasps,) float64: each grasp's weight in the objective")
      .def_property_readonly("baseline_residual", [](const OptimizeResult& r) {
        return Eigen::Map<const Eigen::VectorXd>(r.out.baseline_residual.data(), r.out.baseline_residual.size());
      }, py::return_value_policy::copy, "(blocks,) float64: per grasp in the QP, N m, at the baseline")
      .def_property_readonly("optimized_residual", [](const OptimizeResult& r) {
        return Eigen::Map<const Eigen::VectorXd>(r.out.optimized_residual.data(), r.out.optimized_residual.size());
      }, py::return_value_policy::copy, "(blocks,) float64: per grasp in the QP, N m, at the optimum")
      .def("verdicts", [](const OptimizeResult& r, const std::string& which, const std::string& mode) {
        const int d = which == "baseline" ? 0 : which == "optimized" ? 1 : -1;
        const int k = mode == "tension_free" ? 0 : mode == "at_actuator_force" ? 1 : -1;
        if (d < 0 || k < 0) throw std::invalid_argument("verdicts(design: baseline|optimized, mode: tension_free|at_actuator_force)");
        std::vector<std::string> s;
        for (auto v : r.out.verdicts[d][k].status) s.push_back(analysis::to_string(v));
        return s;
      }, py::arg("design"), py::arg("mode"), "per grasp status of one design in one tension mode (empty if it did not run)")
      .def_property_readonly("warnings", [](const OptimizeResult& r) { return r.out.warnings; })
      .def("to_params_yaml", [](const OptimizeResult& r) {
        if (!r.out.solved()) throw std::invalid_argument("no optimum (status " + std::string(solvers::to_string(r.out.solution.solver.status)) + ")");
        return design::render_params_yaml(r.out);
      }, "the params.yaml text `eigenhand optimize` writes")
      .def("to_json", [](const OptimizeResult& r) {
        if (!r.out.solved()) throw std::invalid_argument("no optimum (status " + std::string(solvers::to_string(r.out.solution.solver.status)) + ")");
        return design::render_params_json(r.out);
      }, "the params.json text `eigenhand optimize` writes")
      .def("to_per_grasp_csv", [](const OptimizeResult& r) { return design::render_per_grasp_csv(r.out); }, "per_grasp.csv's text")
      .def("to_dict", [](const OptimizeResult& r) -> py::object {
        if (r.out.solved()) return json_dict(design::render_params_json(r.out));
        py::dict d;
        d["status"] = solvers::to_string(r.out.solution.solver.status);
        d["message"] = r.out.solution.solver.message;
        d["warnings"] = r.out.warnings;
        return std::move(d);
      }, "params.json as a dict (JSON-ready); without an optimum, status, message and warnings")
      .def("__repr__", [](const OptimizeResult& r) {
        std::string s = "<eigenhand.OptimizeResult " + std::string(solvers::to_string(r.out.solution.solver.status)) + ", " +
                        std::to_string(r.out.pool.grasps.size()) + " grasps";
        if (r.out.solved())
          s += ", stable " + std::to_string(design::primary_stable(r.out, design::kBaseline)) + " -> " +
               std::to_string(design::primary_stable(r.out, design::kOptimized));
        return s + ">";
      });

  m.def("_optimize", &optimize, py::arg("spec"), py::arg("threads") = py::none(), py::arg("backend") = py::none(),
        py::arg("objective") = py::none(), py::arg("transpose") = py::none(), py::arg("strict") = py::none(),
        py::arg("geometry_check") = py::none(), py::arg("package_path") = std::vector<std::string>{},
        "optimize() on a spec file (eigenhand.optimize also takes a dict).");
}

}  // namespace eigenhand::python
