// eigenhand.simulate and eigenhand.candidates: the quasistatic closing of a
// hand on an object mesh (thesis Algorithm 2) from one object pose, and the
// thesis' candidate grasps around an object (§6.3.2), lib/sim.
#include <pybind11/eigen.h>
#include <pybind11/stl.h>

#include <cmath>

#include "lib/model/link_shapes.hpp"
#include "lib/sim/candidates.hpp"
#include "lib/sim/candidates_report.hpp"
#include "lib/sim/closing.hpp"
#include "python/src/bindings.hpp"
#include "python/src/convert.hpp"

namespace py = pybind11;

namespace eigenhand::python {
namespace {

// The closing settings a dict gives (the CLI's closing flags, with _ for -).
sim::ClosingSettings closing_settings(const py::dict& d) {
  sim::ClosingSettings s;
  for (const auto& [key, value] : d) {
    const std::string k = key.cast<std::string>();
    if (k == "contact_tolerance") s.contact_tolerance = value.cast<double>();
    else if (k == "max_joint_step") s.max_joint_step = value.cast<double>();
    else if (k == "unbalance_limit") s.unbalance_limit = value.cast<double>();
    else if (k == "min_epsilon") s.min_epsilon = value.cast<double>();
    else if (k == "friction") s.friction = value.cast<double>();
    else if (k == "contact_model") s.contact_model = value.cast<std::string>();
    else if (k == "torsion") s.torsion = value.cast<double>();
    else if (k == "friction_edges") s.friction_edges = value.cast<int>();
    else if (k == "gws_friction_edges") s.gws_friction_edges = value.cast<int>();
    else if (k == "contact_patches") s.contact_patches = value.cast<bool>();
    else if (k == "max_steps") s.max_steps = value.cast<int>();
    else if (k == "hold_object") s.hold_object = value.cast<bool>();
    else
      throw std::invalid_argument("closing: unknown setting '" + k + "' (contact_tolerance, max_joint_step, unbalance_limit, min_epsilon, "
                                  "friction, contact_model, torsion, friction_edges, gws_friction_edges, contact_patches, max_steps, hold_object)");
  }
  std::string why;
  if (!s.IsValid(&why)) throw std::invalid_argument("closing: " + why);
  return s;
}

// One closing's outcome, with the pose it started from.
struct Closing {
  DesignPtr design;
  sim::CandidateResult r;
};

Eigen::MatrixX3d contact_rows(const sim::ClosingResult& c, bool normals) {
  Eigen::MatrixX3d m(c.contacts.size(), 3);
  for (std::size_t i = 0; i < c.contacts.size(); ++i) m.row(i) = (normals ? c.contacts[i].normal : c.contacts[i].position).transpose();
  return m;
}

std::string outcome(const sim::CandidateResult& r) { return r.miss ? "miss" : sim::to_string(r.closing.status); }

py::dict closing_dict(const Closing& c) {
  const auto& k = c.r.closing;
  py::dict d;
  d["outcome"] = outcome(c.r);
  d["message"] = k.message;
  d["posture"] = std::vector<double>(k.q.data(), k.q.data() + k.q.size());
  py::list contacts;
  for (const auto& ct : k.contacts) {
    py::dict e;
    e["link"] = c.design->links[ct.link].name;
    e["position"] = std::vector<double>{ct.position.x(), ct.position.y(), ct.position.z()};
    e["normal"] = std::vector<double>{ct.normal.x(), ct.normal.y(), ct.normal.z()};
    contacts.append(e);
  }
  d["contacts"] = contacts;
  auto number = [](double v) -> py::object { return std::isfinite(v) ? py::object(py::float_(v)) : py::object(py::none()); };
  d["actuation"] = k.actuation;
  d["max_unbalance"] = number(k.max_unbalance);
  d["final_unbalance"] = number(k.final_unbalance);
  d["epsilon"] = number(k.epsilon);
  d["advance"] = c.r.advance;
  d["steps"] = k.steps;
  return d;
}

Closing simulate(const DesignPtr& design, const py::object& mesh, const Eigen::Vector3d& position, const Eigen::Vector3d& rpy,
                 const py::dict& closing, bool allow_open, double scale) {
  const sim::ClosingSettings s = closing_settings(closing);
  const geometry::Mesh om = mesh_argument(mesh, allow_open, scale);
  py::gil_scoped_release unlocked;
  const model::HandModel& m = *design;
  const std::vector<double> values = m.parameter_values();
  const sim::HandGeometry hand = sim::make_hand_geometry(m, model::load_link_meshes(m));
  const geometry::CollisionMesh object(om);
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.translation() = position;
  T.linear() = (Eigen::AngleAxisd(rpy[2], Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(rpy[1], Eigen::Vector3d::UnitY()) *
                Eigen::AngleAxisd(rpy[0], Eigen::Vector3d::UnitX()))
                   .toRotationMatrix();
  Closing c{design, {}};
  c.r.object_pose = T;
  c.r.object_origin = T * (0.5 * (om.vertices.colwise().minCoeff() + om.vertices.colwise().maxCoeff()).transpose());
  c.r.closing = sim::simulate_closing(m, values, hand, object, T, c.r.object_origin, s);
  return c;
}

struct Candidates {
  DesignPtr design;
  std::string object;
  int friction_edges = 8;
  std::vector<sim::CandidateResult> r;
};

Candidates candidates(const DesignPtr& design, const py::object& mesh, int count, const py::object& threads, double margin,
                      const std::optional<Eigen::Vector3d>& approach, const std::optional<Eigen::Vector3d>& closing_axis,
                      const py::dict& closing, bool allow_open, double scale, const std::string& name) {
  sim::CandidateSettings s;
  s.count = count;
  s.threads = thread_count(threads);
  s.margin = margin;
  s.approach = approach;
  s.closing_axis = closing_axis;
  s.closing = closing_settings(closing);
  std::string why;
  if (!s.IsValid(&why)) throw std::invalid_argument(why);
  const geometry::Mesh om = mesh_argument(mesh, allow_open, scale);
  Candidates out{design, name, s.closing.friction_edges, {}};
  py::gil_scoped_release unlocked;
  const model::HandModel& m = *design;
  const sim::HandGeometry hand = sim::make_hand_geometry(m, model::load_link_meshes(m));
  out.r = sim::run_candidates(m, m.parameter_values(), hand, geometry::CollisionMesh(om), s);
  return out;
}

template <class F>
Eigen::VectorXd per_candidate(const Candidates& c, F f) {
  Eigen::VectorXd v(c.r.size());
  for (std::size_t i = 0; i < c.r.size(); ++i) v[i] = f(c.r[i]);
  return v;
}

const double kNoValue = std::nan("");

}  // namespace

sim::ClosingSettings closing_settings_from(const py::dict& d) { return closing_settings(d); }

void bind_sim(py::module_& m) {
  py::class_<Closing>(m, "Closing", "One quasistatic closing (thesis Algorithm 2): final posture, contacts and verdict.")
      .def_property_readonly("outcome", [](const Closing& c) { return outcome(c.r); },
                             "stable, unbalanced, slip, closing_slip, closing_unbalanced, low_epsilon, no_contact, "
                             "initial_collision, step_limit, solver_failure (or miss for a candidate that passed the object)")
      .def_property_readonly("message", [](const Closing& c) { return c.r.closing.message; })
      .def_property_readonly("posture", [](const Closing& c) { return c.r.closing.q; }, "(dofs,) float64, rad")
      .def_property_readonly("contact_links", [](const Closing& c) {
        std::vector<std::string> v;
        for (const auto& k : c.r.closing.contacts) v.push_back(c.design->links[k.link].name);
        return v;
      })
      .def_property_readonly("contact_positions", [](const Closing& c) { return contact_rows(c.r.closing, false); }, "(n, 3) link frame, m")
      .def_property_readonly("contact_normals", [](const Closing& c) { return contact_rows(c.r.closing, true); }, "(n, 3) link frame, unit")
      .def_property_readonly("actuation", [](const Closing& c) { return c.r.closing.actuation; }, "fraction of the actuator forces reached")
      .def_property_readonly("max_unbalance", [](const Closing& c) { return c.r.closing.max_unbalance; }, "N, over the contact events")
      .def_property_readonly("final_unbalance", [](const Closing& c) { return c.r.closing.final_unbalance; }, "N; NaN if infeasible")
      .def_property_readonly("epsilon", [](const Closing& c) { return c.r.closing.epsilon; }, "GWS epsilon of the final contacts (NaN unless balanced)")
      .def_property_readonly("advance", [](const Closing& c) { return c.r.advance; }, "m travelled along the approach (candidates)")
      .def_property_readonly("steps", [](const Closing& c) { return c.r.closing.steps; })
      .def_property_readonly("object_pose", [](const Closing& c) { return Eigen::Matrix4d(c.r.object_pose.matrix()); },
                             "4x4: the object's frame in the hand's base frame at the start of closing")
      .def_property_readonly("object_origin", [](const Closing& c) { return Eigen::Vector3d(c.r.object_origin); }, "base frame, m")
      .def("to_dict", &closing_dict)
      .def("__repr__", [](const Closing& c) {
        return "<eigenhand.Closing " + outcome(c.r) + ": " + std::to_string(c.r.closing.contacts.size()) + " contacts>";
      });

  py::class_<Candidates>(m, "CandidatesResult", "Every candidate grasp of one object, in start-pose order.")
      .def_readonly("object", &Candidates::object)
      .def("__len__", [](const Candidates& c) { return c.r.size(); })
      .def("__getitem__", [](const Candidates& c, int i) {
        if (i < 0) i += static_cast<int>(c.r.size());
        if (i < 0 || i >= static_cast<int>(c.r.size())) throw py::index_error("candidate index out of range");
        return Closing{c.design, c.r[i]};
      })
      .def_property_readonly("outcome", [](const Candidates& c) {
        std::vector<std::string> v;
        for (const auto& r : c.r) v.push_back(outcome(r));
        return v;
      })
      .def_property_readonly("contacts", [](const Candidates& c) {
        Eigen::VectorXi v(c.r.size());
        for (std::size_t i = 0; i < c.r.size(); ++i) v[i] = c.r[i].miss ? 0 : static_cast<int>(c.r[i].closing.contacts.size());
        return v;
      }, "(n,) int32: final contacts per candidate")
      .def_property_readonly("max_unbalance", [](const Candidates& c) {
        return per_candidate(c, [](const sim::CandidateResult& r) { return r.miss ? kNoValue : r.closing.max_unbalance; });
      }, "(n,) float64, N (NaN for a miss)")
      .def_property_readonly("final_unbalance", [](const Candidates& c) {
        return per_candidate(c, [](const sim::CandidateResult& r) { return r.miss ? kNoValue : r.closing.final_unbalance; });
      }, "(n,) float64, N")
      .def_property_readonly("epsilon", [](const Candidates& c) {
        return per_candidate(c, [](const sim::CandidateResult& r) { return r.miss ? kNoValue : r.closing.epsilon; });
      }, "(n,) float64")
      .def_property_readonly("actuation", [](const Candidates& c) {
        return per_candidate(c, [](const sim::CandidateResult& r) { return r.miss ? kNoValue : r.closing.actuation; });
      }, "(n,) float64")
      .def_property_readonly("advance", [](const Candidates& c) {
        return per_candidate(c, [](const sim::CandidateResult& r) { return r.advance; });
      }, "(n,) float64, m")
      .def_property_readonly("stiffness", [](const Candidates& c) {
        return per_candidate(c, [&c](const sim::CandidateResult& r) {
          return sim::candidate_stiffness(*c.design, c.friction_edges, c.object, r);
        });
      }, "(n,) float64, N/m: the smallest eigenvalue of the grasp stiffness K in the metric (f, tau/rho) per (v, rho w)\n"
         "about the final QP (contacts 1000 N/m, tendon at constant tension), the CSV's column; NaN unless that QP is stable")
      .def("ranking", [](const Candidates& c, const std::string& by) {
        if (by != "epsilon" && by != "stiffness")
          throw std::invalid_argument("by: expected epsilon or stiffness, got '" + by + "'");
        std::vector<double> k;
        for (const auto& r : c.r) k.push_back(sim::candidate_stiffness(*c.design, c.friction_edges, c.object, r));
        const auto order = sim::rank_candidates(c.r, k, by == "stiffness" ? sim::RankBy::stiffness : sim::RankBy::epsilon);
        return std::vector<std::size_t>(order.begin(), order.end());
      }, py::arg("by") = "epsilon",
         "indices of the stable candidates, best first by epsilon or stiffness (larger first; ties by epsilon, then\n"
         "pose order): the order of `eigenhand candidates --rank-by` in its pools")
      .def_property_readonly("touched", [](const Candidates& c) {
        int n = 0;
        for (const auto& r : c.r) n += sim::touched(r);
        return n;
      }, "candidates whose hand touched the object (the thesis' #G)")
      .def_property_readonly("stable", [](const Candidates& c) {
        int n = 0;
        for (const auto& r : c.r) n += !r.miss && sim::is_stable(r.closing.status);
        return n;
      })
      .def("to_pool", [](const Candidates& c) {
        auto h = std::make_shared<PoolHolder>();
        h->design = c.design;
        h->pool.file = "candidates of " + c.object;
        h->pool.design = c.design->name;
        h->pool.friction_edges = c.friction_edges;
        for (const auto& r : c.r)
          if (sim::touched(r))
            h->pool.grasps.push_back(sim::closing_grasp(r.closing, r.object_origin, c.object + "-" + std::to_string(r.start.index), c.object));
        return h;
      }, "a Pool of the candidates that touched the object (final postures and contacts), ids OBJECT-INDEX")
      .def("to_dict", [](const Candidates& c) {
        py::list l;
        for (const auto& r : c.r) l.append(closing_dict(Closing{c.design, r}));
        py::dict d;
        d["object"] = c.object;
        d["candidates"] = l;
        return d;
      })
      .def("__repr__", [](const Candidates& c) {
        int touched = 0, stable = 0;
        for (const auto& r : c.r) touched += sim::touched(r), stable += !r.miss && sim::is_stable(r.closing.status);
        return "<eigenhand.CandidatesResult " + c.object + ": " + std::to_string(c.r.size()) + " candidates, touched " +
               std::to_string(touched) + ", stable " + std::to_string(stable) + ">";
      });

  m.def("simulate", &simulate, py::arg("design"), py::arg("mesh"), py::arg("position") = Eigen::Vector3d::Zero(),
        py::arg("rpy") = Eigen::Vector3d::Zero(), py::arg("closing") = py::dict(), py::arg("allow_open") = false,
        py::arg("scale") = 1.0,
        "Closes the hand on `mesh` (a path, or (vertices (n,3) float64, faces (m,3) int)) placed at `position` (m)\n"
        "and `rpy` (rad, about fixed x, y, z) in the hand's base frame, as `eigenhand simulate --position --rpy`.\n"
        "closing: settings (contact_tolerance, friction, contact_model, torsion, min_epsilon, ...). scale: metres per mesh unit.");
  m.def("candidates", &candidates, py::arg("design"), py::arg("mesh"), py::arg("count") = 400, py::arg("threads") = py::none(),
        py::arg("margin") = 0.01, py::arg("approach") = py::none(), py::arg("closing_axis") = py::none(),
        py::arg("closing") = py::dict(), py::arg("allow_open") = false, py::arg("scale") = 1.0, py::arg("name") = "object",
        "The thesis' candidate grasps of one object (as `eigenhand candidates`): `count` approaches along the axes of\n"
        "its bounding box, each closed. margin: m between hand and box at the start. The GIL is released while it runs.");
}

}  // namespace eigenhand::python
