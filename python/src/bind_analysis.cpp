// eigenhand.analyze: the per-grasp equilibrium QP of every grasp of a pool
// (lib/analysis/pool_analysis), as `eigenhand analyze` runs it; the result's
// arrays are views of its own storage (no copies).
#include <pybind11/eigen.h>
#include <pybind11/stl.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <map>
#include <optional>

#include "lib/analysis/pool_analysis.hpp"
#include "lib/analysis/report.hpp"
#include "lib/blocks/grasp_blocks.hpp"
#include "python/src/bindings.hpp"
#include "python/src/convert.hpp"

namespace py = pybind11;

namespace eigenhand::python {
namespace {

using RowMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

struct AnalysisResult {
  DesignPtr design;
  PoolPtr pool;
  analysis::EquilibriumSettings settings;
  std::vector<analysis::EquilibriumResult> results;
  std::vector<std::string> status, backend;
  Eigen::VectorXi status_code, contact_offsets, iterations;
  Eigen::VectorXd unbalanced, total_normal_force, joint_residual, normal_forces;
  RowMatrix tendon_forces, object_wrench, joint_torques;
  std::map<std::string, int> counts;
};

// The actuation's joint torques at each grasp's posture, J_d' t + tau_spring
// (N m, or N for a prismatic joint), with the tensions t the QP found; NaN
// where it found none (a solver failure) or a tendon is undefined there.
RowMatrix joint_torques(const model::HandModel& m, const pool::Pool& p, const std::vector<analysis::EquilibriumResult>& rs,
                        const std::optional<double>& fixed_tension) {
  RowMatrix out = RowMatrix::Constant(static_cast<Eigen::Index>(rs.size()), m.dofs(), std::numeric_limits<double>::quiet_NaN());
  const model::ResolvedActuation act = model::resolve_actuation(m, m.parameter_values());
  blocks::GraspBlocks b;
  for (std::size_t i = 0; i < rs.size(); ++i) {
    if (rs[i].status == analysis::GraspStatus::solver_failure) continue;
    blocks::build_grasp_blocks(m, act, p.grasps[i], p.friction_edges, b);
    // A fixed tension is not an unknown of the QP: every tendon then pulls with it.
    const Eigen::VectorXd t =
        fixed_tension ? Eigen::VectorXd::Constant(b.Jd.rows(), *fixed_tension) : rs[i].tendon_forces;
    if (!t.allFinite()) continue;
    if (!b.tendons_defined || t.size() != b.Jd.rows()) continue;
    out.row(static_cast<Eigen::Index>(i)) = (b.Jd.transpose() * t + b.tau_spring).transpose();
  }
  return out;
}

AnalysisResult collect(DesignPtr design, PoolPtr pool, const analysis::EquilibriumSettings& s,
                       std::vector<analysis::EquilibriumResult> results) {
  AnalysisResult r{std::move(design), std::move(pool), s, std::move(results), {}, {}, {}, {}, {}, {}, {}, {}, {}, {}, {}, {}, {}};
  const std::size_t g = r.results.size();
  r.status_code.resize(g);
  r.iterations.resize(g);
  r.contact_offsets.resize(g + 1);
  r.unbalanced.resize(g);
  r.total_normal_force.resize(g);
  r.joint_residual.resize(g);
  r.object_wrench.resize(g, 6);
  Eigen::Index actuators = 0;
  r.contact_offsets[0] = 0;
  for (std::size_t i = 0; i < g; ++i) {
    r.contact_offsets[i + 1] = r.contact_offsets[i] + static_cast<int>(r.results[i].normal_forces.size());
    actuators = std::max(actuators, r.results[i].tendon_forces.size());
  }
  r.normal_forces.resize(r.contact_offsets[g]);
  r.tendon_forces = RowMatrix::Constant(g, actuators, std::numeric_limits<double>::quiet_NaN());
  for (const char* name : {"stable", "unbalanced", "slip", "solver_failure"}) r.counts[name] = 0;
  for (std::size_t i = 0; i < g; ++i) {
    const auto& e = r.results[i];
    r.status.push_back(analysis::to_string(e.status));
    r.backend.push_back(e.backend);
    r.counts[r.status.back()]++;
    r.status_code[i] = static_cast<int>(e.status);
    r.iterations[i] = e.iterations;
    r.unbalanced[i] = e.unbalanced;
    r.total_normal_force[i] = e.total_normal_force;
    r.joint_residual[i] = e.joint_residual;
    r.object_wrench.row(i) = e.object_wrench.transpose();
    r.normal_forces.segment(r.contact_offsets[i], e.normal_forces.size()) = e.normal_forces;
    r.tendon_forces.row(i).head(e.tendon_forces.size()) = e.tendon_forces.transpose();
  }
  r.joint_torques = joint_torques(*r.design, r.pool->pool, r.results, r.settings.tendon_force);
  return r;
}

std::string analysis_json_text(const AnalysisResult& r) {
  analysis::ReportContext ctx{r.design->name, r.design->design_file, r.pool->pool.file, &r.settings};
  return analysis::render_json(ctx, r.pool->pool, r.results);
}

AnalysisResult analyze(const DesignPtr& design, const PoolPtr& pool, const py::object& tendon_force, const std::string& backend,
                       const py::object& threads) {
  check_pool_design(*design, *pool);
  analysis::PoolAnalysisSettings s;
  s.threads = thread_count(threads);
  if (!tendon_force.is_none()) {
    const double f = tendon_force.cast<double>();
    if (!(f >= 0 && f <= 1e4)) throw std::invalid_argument("tendon_force: " + std::to_string(f) + " N is outside [0, 10000]");
    s.equilibrium.tendon_force = f;
  }
  if (backend == "active_set") s.equilibrium.backend = solvers::Backend::active_set;
  else if (backend == "ipopt") s.equilibrium.backend = solvers::Backend::ipopt;
  else throw std::invalid_argument("backend: expected active_set or ipopt, got '" + backend + "'");
  std::vector<analysis::EquilibriumResult> results;
  {
    py::gil_scoped_release unlocked;
    results = analysis::analyze_pool(*design, pool->pool, s);
  }
  return collect(design, pool, s.equilibrium, std::move(results));
}

// The C++ call alone, for the benchmark (tools/bench/python_analyze.py):
// wall seconds of analyze_pool on the same inputs, no Python objects built.
double analyze_seconds(const DesignPtr& design, const PoolPtr& pool, int threads) {
  check_pool_design(*design, *pool);
  analysis::PoolAnalysisSettings s;
  s.threads = threads;
  py::gil_scoped_release unlocked;
  const auto start = std::chrono::steady_clock::now();
  const auto results = analysis::analyze_pool(*design, pool->pool, s);
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace

void bind_analysis(py::module_& m) {
  py::class_<AnalysisResult>(m, "AnalysisResult",
      "Per-grasp equilibrium of a pool, in pool order (thesis §6.3). Arrays are read-only views.")
      .def_property_readonly("ids", [](const AnalysisResult& r) { return py::cast(r.pool).attr("ids"); })
      .def_readonly("status", &AnalysisResult::status, "per grasp: stable, unbalanced, slip or solver_failure")
      .def_readonly("status_code", &AnalysisResult::status_code,
                    "(grasps,) int32: 0 stable, 1 unbalanced, 2 slip, 3 solver_failure")
      .def_readonly("unbalanced", &AnalysisResult::unbalanced,
                    "(grasps,) float64: ||W (G y)||, the net object wrench left (N; torques divided by length_scale)")
      .def_readonly("total_normal_force", &AnalysisResult::total_normal_force, "(grasps,) float64: sum of normal forces, N")
      .def_readonly("joint_residual", &AnalysisResult::joint_residual,
                    "(grasps,) float64: largest joint balance residual, N m")
      .def_readonly("normal_forces", &AnalysisResult::normal_forces,
                    "(contacts,) float64, N: flat, grasp i's are normal_forces[contact_offsets[i]:contact_offsets[i+1]]")
      .def_readonly("contact_offsets", &AnalysisResult::contact_offsets, "(grasps+1,) int32")
      .def_readonly("tendon_forces", &AnalysisResult::tendon_forces, "(grasps, actuators) float64, N")
      .def_readonly("joint_torques", &AnalysisResult::joint_torques,
                    "(grasps, dofs) float64, N m (N for a prismatic joint): the tendons' and springs' torque J_d' t + "
                    "tau_spring at each grasp's posture with the tensions found; NaN where none were")
      .def_readonly("object_wrench", &AnalysisResult::object_wrench,
                    "(grasps, 6) float64: G y, force (N) and torque (N m) on the object about its origin")
      .def_readonly("iterations", &AnalysisResult::iterations, "(grasps,) int32: solver iterations")
      .def_readonly("backend", &AnalysisResult::backend, "per grasp: the solver that gave the answer")
      .def_readonly("counts", &AnalysisResult::counts, "grasps per status")
      .def("normal_forces_of", [](const AnalysisResult& r, int i) -> Eigen::Ref<const Eigen::VectorXd> {
        if (i < 0 || i + 1 >= r.contact_offsets.size()) throw py::index_error("grasp index out of range");
        return r.normal_forces.segment(r.contact_offsets[i], r.contact_offsets[i + 1] - r.contact_offsets[i]);
      }, py::arg("grasp"), py::return_value_policy::reference_internal, "grasp i's normal forces, N (a view)")
      .def("__len__", [](const AnalysisResult& r) { return r.results.size(); })
      .def("to_json", &analysis_json_text, "the JSON text `eigenhand analyze --json` writes for the same inputs")
      .def("to_csv", [](const AnalysisResult& r) { return analysis::render_csv(r.pool->pool, r.results); },
           "the CSV text `eigenhand analyze --csv` writes")
      .def("to_dict", [](const AnalysisResult& r) { return json_dict(analysis_json_text(r)); }, "to_json() as a dict (JSON-ready)")
      .def("__repr__", [](const AnalysisResult& r) {
        return "<eigenhand.AnalysisResult " + std::to_string(r.results.size()) + " grasps: stable " +
               std::to_string(r.counts.at("stable")) + ", unbalanced " + std::to_string(r.counts.at("unbalanced")) +
               ", slip " + std::to_string(r.counts.at("slip")) + ", solver_failure " +
               std::to_string(r.counts.at("solver_failure")) + ">";
      });

  m.def("analyze", &analyze, py::arg("design"), py::arg("pool"), py::arg("tendon_force") = py::none(),
        py::arg("backend") = "active_set", py::arg("threads") = py::none(),
        "Equilibrium QP of every grasp (as `eigenhand analyze`). tendon_force: fix every tendon tension, N\n"
        "(None: tensions are unknowns). backend: active_set or ipopt. threads: None or 0 = every core.\n"
        "A solver failure is a status (solver_failure), not an exception. The GIL is released while it runs.");
  m.def("_analyze_seconds", &analyze_seconds, py::arg("design"), py::arg("pool"), py::arg("threads") = 1,
        "wall seconds of the C++ pool analysis alone (benchmarks)");
}

}  // namespace eigenhand::python
