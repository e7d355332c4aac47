// eigenhand.stiffness: the grasp stiffness of every stable grasp of a pool
// (lib/stiffness/pool_stiffness), as `eigenhand stiffness` computes it: K,
// its spectrum and rank, the quality measures (the smallest eigenvalue in
// the scaled metric, the largest wrench along each axis before a slip), the
// compliance, the controllable internal forces and motions, the
// manipulability ellipsoids. Fixed-size matrices are stacked per grasp
// (NaN for a grasp without K); the others are per-grasp lists (None).
#include <pybind11/eigen.h>
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <cmath>
#include <limits>
#include <optional>

#include "lib/stiffness/stiffness_report.hpp"
#include "python/src/bindings.hpp"
#include "python/src/convert.hpp"

namespace py = pybind11;

namespace eigenhand::python {
namespace {

struct StiffnessResult {
  DesignPtr design;
  PoolPtr pool;
  pool::Pool grasps;  // the pool's grasps analysed (all, or the one `grasp` names)
  stiffness::StiffnessReportContext context;
  std::vector<stiffness::GraspStiffnessResult> r;
};

const double kNaN = std::numeric_limits<double>::quiet_NaN();

// (grasps, rows, cols) from a per-grasp fixed-size matrix; NaN where not analysed.
template <class F>
py::array_t<double> stacked(const StiffnessResult& s, Eigen::Index rows, Eigen::Index cols, F f) {
  const auto g = static_cast<py::ssize_t>(s.r.size());
  py::array_t<double> a({g, static_cast<py::ssize_t>(rows), static_cast<py::ssize_t>(cols)});
  auto v = a.mutable_unchecked<3>();
  for (py::ssize_t i = 0; i < g; ++i) {
    const auto& e = s.r[static_cast<std::size_t>(i)];
    for (Eigen::Index j = 0; j < rows; ++j)
      for (Eigen::Index k = 0; k < cols; ++k) v(i, j, k) = e.analysed ? f(e)(j, k) : kNaN;
  }
  return a;
}

// (grasps, 6) from a per-grasp vector of six.
template <class F>
Eigen::Matrix<double, Eigen::Dynamic, 6, Eigen::RowMajor> rows6(const StiffnessResult& s, F f) {
  Eigen::Matrix<double, Eigen::Dynamic, 6, Eigen::RowMajor> m(static_cast<Eigen::Index>(s.r.size()), 6);
  for (std::size_t i = 0; i < s.r.size(); ++i)
    for (int k = 0; k < 6; ++k) m(static_cast<Eigen::Index>(i), k) = s.r[i].analysed ? f(s.r[i], k) : kNaN;
  return m;
}

template <class F>
Eigen::VectorXd per_grasp(const StiffnessResult& s, F f) {
  Eigen::VectorXd v(static_cast<Eigen::Index>(s.r.size()));
  for (std::size_t i = 0; i < s.r.size(); ++i) v[static_cast<Eigen::Index>(i)] = s.r[i].analysed ? f(s.r[i]) : kNaN;
  return v;
}

// -1 where not analysed.
template <class F>
Eigen::VectorXi per_grasp_int(const StiffnessResult& s, F f) {
  Eigen::VectorXi v(static_cast<Eigen::Index>(s.r.size()));
  for (std::size_t i = 0; i < s.r.size(); ++i) v[static_cast<Eigen::Index>(i)] = s.r[i].analysed ? f(s.r[i]) : -1;
  return v;
}

// A list with each grasp's matrix, None where not analysed.
template <class F>
py::list per_grasp_matrix(const StiffnessResult& s, F f) {
  py::list l;
  for (const auto& e : s.r) {
    if (e.analysed) l.append(py::cast(Eigen::MatrixXd(f(e))));
    else l.append(py::none());
  }
  return l;
}

py::list ellipsoids(const StiffnessResult& s, const stiffness::Ellipsoid stiffness::GraspStiffness::*which) {
  py::list l;
  for (const auto& e : s.r) {
    if (!e.analysed) {
      l.append(py::none());
      continue;
    }
    const stiffness::Ellipsoid& el = e.stiffness.*which;
    l.append(py::make_tuple(py::cast(Eigen::MatrixXd(el.axes)), py::cast(Eigen::VectorXd(el.lengths))));
  }
  return l;
}

double in_range(const char* name, double v, double lo, double hi, const char* unit, bool open_low) {
  if (!std::isfinite(v) || (open_low ? v <= lo : v < lo) || v > hi)
    throw std::invalid_argument(std::string(name) + ": " + py::repr(py::float_(v)).cast<std::string>() + " " + unit +
                                " is outside " + (open_low ? "(" : "[") + py::repr(py::float_(lo)).cast<std::string>() +
                                ", " + py::repr(py::float_(hi)).cast<std::string>() + "]");
  return v;
}

StiffnessResult stiffness_of(const DesignPtr& design, const PoolPtr& pool, const py::object& contact_stiffness,
                             bool contact_model_stiffness, double tangential_ratio, const std::string& tendon,
                             const py::object& tendon_stiffness, const py::object& tendon_force, bool geometric_terms,
                             const std::optional<std::string>& grasp, const py::object& threads) {
  check_pool_design(*design, *pool);
  stiffness::PoolStiffnessSettings s;
  s.threads = thread_count(threads);
  if (contact_model_stiffness && !contact_stiffness.is_none())
    throw std::invalid_argument("give contact_stiffness or contact_model_stiffness, not both");
  s.contact.source = contact_model_stiffness ? stiffness::ContactStiffnessSettings::Source::soft_model
                                             : stiffness::ContactStiffnessSettings::Source::given;
  if (!contact_stiffness.is_none())
    s.contact.normal = in_range("contact_stiffness", contact_stiffness.cast<double>(), 0, 1e9, "N/m", true);
  s.contact.tangential_ratio = in_range("tangential_ratio", tangential_ratio, 0, 1e3, "", false);
  if (tendon != "constant" && tendon != "locked")
    throw std::invalid_argument("tendon: expected constant or locked, got '" + tendon + "'");
  if (tendon == "locked" && tendon_stiffness.is_none())
    throw std::invalid_argument("tendon 'locked' needs tendon_stiffness, N/m (the tendon's stiffness, > 0)");
  if (tendon != "locked" && !tendon_stiffness.is_none())
    throw std::invalid_argument("tendon_stiffness applies to tendon='locked' only");
  s.stiffness.tendon = tendon == "locked" ? stiffness::TendonModel::locked : stiffness::TendonModel::constant_force;
  if (!tendon_stiffness.is_none())
    s.stiffness.tendon_stiffness = in_range("tendon_stiffness", tendon_stiffness.cast<double>(), 0, 1e9, "N/m", true);
  s.stiffness.geometric_terms = geometric_terms;
  std::optional<double> force;
  if (!tendon_force.is_none()) {
    force = in_range("tendon_force", tendon_force.cast<double>(), 0, 1e4, "N", false);
    s.equilibrium.tendon_force = *force;
  }
  StiffnessResult out{design, pool, pool->pool, {}, {}};
  if (grasp) {
    std::vector<pool::Grasp> keep;
    for (const auto& g : out.grasps.grasps)
      if (g.id == *grasp) keep.push_back(g);
    if (keep.empty())
      throw io::InputError(out.grasps.file, 0, "grasp: no grasp with id '" + *grasp + "' (give an id the pool has)");
    out.grasps.grasps = keep;
  }
  out.context = stiffness::stiffness_report_context(design->name, design->design_file, out.grasps.file, s.contact,
                                                    s.stiffness, force);
  py::gil_scoped_release unlocked;
  out.r = stiffness::pool_stiffness(*design, out.grasps, s);
  return out;
}

std::string stiffness_json_text(const StiffnessResult& s) { return stiffness::render_stiffness_json(s.context, s.grasps, s.r); }

}  // namespace

void bind_stiffness(py::module_& m) {
  using R = StiffnessResult;
  using GS = stiffness::GraspStiffnessResult;
  py::class_<R>(m, "StiffnessResult",
      "Grasp stiffness of every grasp of a pool, in pool order (docs/stiffness.md). SI, base frame, wrenches about\n"
      "each grasp's object_origin. Grasps the equilibrium QP does not find stable have no K: NaN in the stacked\n"
      "arrays, -1 in the integer ones, None in the per-grasp lists.")
      .def_property_readonly("ids", [](const R& s) {
        std::vector<std::string> v;
        for (const auto& g : s.grasps.grasps) v.push_back(g.id);
        return v;
      })
      .def_property_readonly("status", [](const R& s) {
        std::vector<std::string> v;
        for (const auto& e : s.r) v.push_back(analysis::to_string(e.equilibrium.status));
        return v;
      }, "per grasp: the equilibrium's stable, unbalanced, slip or solver_failure")
      .def_property_readonly("analysed", [](const R& s) {
        std::vector<bool> v;
        for (const auto& e : s.r) v.push_back(e.analysed);
        return v;
      }, "per grasp: K computed (the equilibrium is stable)")
      .def_property_readonly("rho", [](const R& s) {
        Eigen::VectorXd v(static_cast<Eigen::Index>(s.r.size()));
        for (std::size_t i = 0; i < s.r.size(); ++i) v[static_cast<Eigen::Index>(i)] = s.r[i].rho;
        return v;
      }, "(grasps,) float64, m: the torque scale of the metric (object_radius or the design's length_scale)")
      .def_property_readonly("K", [](const R& s) { return stacked(s, 6, 6, [](const GS& e) { return e.stiffness.K; }); },
                             "(grasps, 6, 6) float64: object twist (v, w) -> wrench (f, tau) the world applies; N/m, N, N m/rad")
      .def_property_readonly("compliance", [](const R& s) { return stacked(s, 6, 6, [](const GS& e) { return e.stiffness.C; }); },
                             "(grasps, 6, 6) float64: K^-1 (its pseudo-inverse in the scaled metric when rank < 6)")
      .def_property_readonly("eigenvalues", [](const R& s) {
        return rows6(s, [](const GS& e, int k) { return e.stiffness.eigenvalues[k]; });
      }, "(grasps, 6) float64, N/m: of the symmetric part of K in the metric (f, tau/rho) per (v, rho w), ascending")
      .def_property_readonly("eigenvectors", [](const R& s) {
        return stacked(s, 6, 6, [](const GS& e) { return e.stiffness.eigenvectors; });
      }, "(grasps, 6, 6) float64: columns, scaled twists (v, rho w), in the order of eigenvalues")
      .def_property_readonly("rank", [](const R& s) { return per_grasp_int(s, [](const GS& e) { return e.stiffness.rank; }); },
                             "(grasps,) int32: rank of K in the scaled metric")
      .def_property_readonly("hand_rank", [](const R& s) { return per_grasp_int(s, [](const GS& e) { return e.stiffness.hand_rank; }); },
                             "(grasps,) int32: rank of the hand's stiffness A (below its size: the hand has free motions)")
      .def_property_readonly("min_eigenvalue", [](const R& s) {
        return per_grasp(s, [](const GS& e) { return e.quality.min_eigenvalue; });
      }, "(grasps,) float64, N/m: the quality measure, the smallest eigenvalue of K in the scaled metric")
      .def_property_readonly("asymmetry", [](const R& s) { return per_grasp(s, [](const GS& e) { return e.stiffness.asymmetry; }); },
                             "(grasps,) float64: ||K_s - K_s'|| / ||K_s||")
      .def_property_readonly("slip_plus", [](const R& s) {
        return rows6(s, [](const GS& e, int k) { return e.quality.slip_plus[static_cast<std::size_t>(k)]; });
      }, "(grasps, 6) float64: largest wrench along +fx, +fy, +fz (N), +tx, +ty, +tz (N m) before a contact slips; inf: never")
      .def_property_readonly("slip_minus", [](const R& s) {
        return rows6(s, [](const GS& e, int k) { return e.quality.slip_minus[static_cast<std::size_t>(k)]; });
      }, "(grasps, 6) float64: the same along -fx ... -tz")
      .def_property_readonly("slip", [](const R& s) { return rows6(s, [](const GS& e, int k) { return e.quality.slip(k); }); },
                             "(grasps, 6) float64: min(slip_plus, slip_minus), what the grasp resists both ways")
      .def_property_readonly("internal_dimension", [](const R& s) {
        return per_grasp_int(s, [](const GS& e) { return e.stiffness.internal_dimension; });
      }, "(grasps,) int32: dim null(G), every internal force of the contacts")
      .def_property_readonly("internal_forces", [](const R& s) {
        return per_grasp_matrix(s, [](const GS& e) { return e.stiffness.internal_forces; });
      }, "per grasp (contact rows, k): orthonormal basis of the internal forces the actuation controls")
      .def_property_readonly("rigid_body_motions", [](const R& s) {
        return per_grasp_matrix(s, [](const GS& e) { return e.stiffness.rigid_motions; });
      }, "per grasp (6, r): orthonormal basis (scaled twists) of the object motions the actuation imposes unloaded")
      .def_property_readonly("motion_per_input", [](const R& s) {
        return per_grasp_matrix(s, [](const GS& e) { return e.stiffness.motion_per_input; });
      }, "per grasp (6, actuators): object twist per unit actuation input, no external wrench")
      .def_property_readonly("wrench_per_input", [](const R& s) {
        return per_grasp_matrix(s, [](const GS& e) { return e.stiffness.wrench_per_input; });
      }, "per grasp (6, actuators): wrench on a held object per unit actuation input")
      .def_property_readonly("force_per_input", [](const R& s) {
        return per_grasp_matrix(s, [](const GS& e) { return e.stiffness.force_per_input; });
      }, "per grasp (contact rows, actuators): contact-row force change per unit actuation input")
      .def_property_readonly("kinematic_manipulability", [](const R& s) { return ellipsoids(s, &stiffness::GraspStiffness::kinematic); },
                             "per grasp (axes (6, n), semi_axes (n,)): object motion per unit input, scaled twists")
      .def_property_readonly("force_manipulability", [](const R& s) { return ellipsoids(s, &stiffness::GraspStiffness::force); },
                             "per grasp (axes (6, n), semi_axes (n,)): wrench per unit input, scaled wrenches")
      .def_property_readonly("contact_stiffness", [](const R& s) {
        return per_grasp_matrix(s, [](const GS& e) {
          Eigen::MatrixXd k(static_cast<Eigen::Index>(e.stiffness.contacts.size()), 3);
          for (std::size_t c = 0; c < e.stiffness.contacts.size(); ++c)
            k.row(static_cast<Eigen::Index>(c)) << e.stiffness.contacts[c].normal, e.stiffness.contacts[c].tangential,
                e.stiffness.contacts[c].torsional;
          return k;
        });
      }, "per grasp (contacts, 3): normal (N/m), tangential (N/m), torsional (N m/rad) stiffness of each contact")
      .def("__len__", [](const R& s) { return s.r.size(); })
      .def("to_json", &stiffness_json_text, "the JSON text `eigenhand stiffness --json` writes for the same inputs")
      .def("to_csv", [](const R& s) { return stiffness::render_stiffness_csv(s.grasps, s.r); },
           "the CSV text `eigenhand stiffness --csv` writes")
      .def("to_table", [](const R& s) { return stiffness::render_stiffness_table(s.context, s.grasps, s.r); },
           "the table `eigenhand stiffness` prints")
      .def("to_dict", [](const R& s) { return json_dict(stiffness_json_text(s)); }, "to_json() as a dict (null: infinity)")
      .def("__repr__", [](const R& s) {
        int n = 0;
        for (const auto& e : s.r) n += e.analysed;
        return "<eigenhand.StiffnessResult " + std::to_string(s.r.size()) + " grasps, " + std::to_string(n) + " with K>";
      });

  m.def("stiffness", &stiffness_of, py::arg("design"), py::arg("pool"), py::arg("contact_stiffness") = py::none(),
        py::arg("contact_model_stiffness") = false, py::arg("tangential_ratio") = 1.0, py::arg("tendon") = "constant",
        py::arg("tendon_stiffness") = py::none(), py::arg("tendon_force") = py::none(), py::arg("geometric_terms") = true,
        py::arg("grasp") = py::none(), py::arg("threads") = py::none(),
        "Grasp stiffness of every stable grasp (as `eigenhand stiffness`). contact_stiffness: normal stiffness of\n"
        "every contact, N/m (None: 1000); contact_model_stiffness: each contact's from its soft_model instead.\n"
        "tangential_ratio: k_t / k_n. tendon: constant (tension held) or locked (with tendon_stiffness, N/m).\n"
        "tendon_force: fix the equilibrium's tensions, N (None: unknowns of the QP). geometric_terms: the Jacobians',\n"
        "grasp map's and tendon's variation under load. grasp: only the grasp with this id. threads: None or 0 =\n"
        "every core. Bad input raises InputError (FILE:LINE) or ValueError. The GIL is released while it runs.");
}

}  // namespace eigenhand::python
