// eigenhand.plan: eigengrasp planning (thesis ch. 4, Algorithm 1) on one
// object: simulated annealing, then the best distinct pre-grasps closed
// (lib/planner/plan_grasps).
#include <pybind11/eigen.h>
#include <pybind11/stl.h>

#include <filesystem>

#include "lib/model/link_shapes.hpp"
#include "lib/planner/eigengrasps.hpp"
#include "lib/planner/grasp_planner.hpp"
#include "python/src/bindings.hpp"
#include "python/src/convert.hpp"

namespace py = pybind11;

namespace eigenhand::python {

namespace {

struct PlanResult {
  DesignPtr design;
  std::string object;
  int friction_edges = 8;
  planner::PlanResult r;
};

py::dict grasp_dict(const PlanResult& p, const planner::PlannedGrasp& g) {
  py::dict d;
  d["rank"] = g.rank;
  d["quality"] = g.quality;
  d["form_closed"] = g.form_closed;
  d["outcome"] = sim::to_string(g.closing.status);
  d["epsilon"] = g.gws.epsilon;
  d["pregrasp"] = std::vector<double>(g.pregrasp.data(), g.pregrasp.data() + g.pregrasp.size());
  d["posture"] = std::vector<double>(g.closing.q.data(), g.closing.q.data() + g.closing.q.size());
  d["contacts"] = g.closing.contacts.size();
  return d;
}

PlanResult plan(const DesignPtr& design, const py::object& mesh, const py::object& eigengrasps, long iterations, int best,
                std::uint64_t seed, const py::dict& closing, const py::object& threads, bool allow_open, double scale,
                const std::string& name) {
  const sim::ClosingSettings cs = closing_settings_from(closing);
  const int n = thread_count(threads);
  const std::string file = eigengrasps.is_none()
                               ? std::filesystem::path(design->design_file).parent_path().string()
                               : path_argument(eigengrasps);
  planner::PlannerSettings ps;
  ps.annealing.iterations = iterations;
  ps.annealing.best_count = best;
  ps.annealing.seed = seed;
  std::string why;
  if (!ps.annealing.IsValid(&why)) throw std::invalid_argument(why);
  const geometry::Mesh om = mesh_argument(mesh, allow_open, scale);
  PlanResult out{design, name, cs.friction_edges, {}};
  py::gil_scoped_release unlocked;
  const model::HandModel& m = *design;
  const planner::EigengraspFile eg = planner::load_eigengrasps(file, m);
  const sim::HandGeometry hand = sim::make_hand_geometry(m, model::load_link_meshes(m));
  out.r = planner::plan_grasps(m, eg, hand, om, name, ps, cs, n);
  return out;
}

}  // namespace

void bind_planner(py::module_& m) {
  py::class_<PlanResult>(m, "PlanResult", "The best distinct pre-grasps of an annealing run, each closed.")
      .def_property_readonly("form_closed", [](const PlanResult& p) { return p.r.form_closed; }, "closed grasps that are form-closed")
      .def_property_readonly("annealing_status", [](const PlanResult& p) { return std::string(planner::to_string(p.r.annealing.status)); })
      .def_property_readonly("quality", [](const PlanResult& p) {
        Eigen::VectorXd q(p.r.grasps.size());
        for (std::size_t i = 0; i < p.r.grasps.size(); ++i) q[i] = p.r.grasps[i].quality;
        return q;
      }, "(best,) float64: the pre-grasps' contact-distance quality Q (4.6)")
      .def_property_readonly("epsilon", [](const PlanResult& p) {
        Eigen::VectorXd q(p.r.grasps.size());
        for (std::size_t i = 0; i < p.r.grasps.size(); ++i) q[i] = p.r.grasps[i].gws.epsilon;
        return q;
      }, "(best,) float64: GWS epsilon of each closed grasp")
      .def_property_readonly("outcome", [](const PlanResult& p) {
        std::vector<std::string> v;
        for (const auto& g : p.r.grasps) v.push_back(sim::to_string(g.closing.status));
        return v;
      })
      .def_property_readonly("pregrasps", [](const PlanResult& p) {
        Eigen::MatrixXd q(p.r.grasps.size(), p.design->dofs());
        for (std::size_t i = 0; i < p.r.grasps.size(); ++i) q.row(i) = p.r.grasps[i].pregrasp.transpose();
        return q;
      }, "(best, dofs) float64, rad")
      .def_property_readonly("anneal_seconds", [](const PlanResult& p) { return p.r.anneal_seconds; })
      .def_property_readonly("closing_seconds", [](const PlanResult& p) { return p.r.closing_seconds; })
      .def("to_pool", [](const PlanResult& p) {
        auto h = std::make_shared<PoolHolder>();
        h->design = p.design;
        h->pool.file = "plan of " + p.object;
        h->pool.design = p.design->name;
        h->pool.friction_edges = p.friction_edges;
        for (const auto& g : p.r.grasps)
          if (g.form_closed) h->pool.grasps.push_back(g.grasp);
        return h;
      }, "a Pool of the form-closed planned grasps")
      .def("to_dict", [](const PlanResult& p) {
        py::list l;
        for (const auto& g : p.r.grasps) l.append(grasp_dict(p, g));
        py::dict d;
        d["object"] = p.object;
        d["form_closed"] = p.r.form_closed;
        d["grasps"] = l;
        return d;
      })
      .def("__len__", [](const PlanResult& p) { return p.r.grasps.size(); })
      .def("__repr__", [](const PlanResult& p) {
        return "<eigenhand.PlanResult " + p.object + ": " + std::to_string(p.r.grasps.size()) + " pre-grasps, form-closed " +
               std::to_string(p.r.form_closed) + ">";
      });

  m.def("plan", &plan, py::arg("design"), py::arg("mesh"), py::arg("eigengrasps") = py::none(), py::arg("iterations") = 20000,
        py::arg("best") = 20, py::arg("seed") = 1, py::arg("closing") = py::dict(), py::arg("threads") = py::none(),
        py::arg("allow_open") = false, py::arg("scale") = 1.0, py::arg("name") = "object",
        "Eigengrasp planning on one object (as one run of `eigenhand plan`): annealing for `iterations` steps from\n"
        "`seed`, the `best` distinct pre-grasps closed. eigengrasps: file or folder (None: the design's folder).\n"
        "The GIL is released while it runs.");
}

}  // namespace eigenhand::python
