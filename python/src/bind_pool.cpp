// eigenhand.Pool: grasp pools read from eigenhand-pool/1 files (load_pool) or
// built in memory from arrays (Pool.from_arrays), checked as the loader
// checks a file.
#include <pybind11/eigen.h>
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <cmath>
#include <set>

#include "lib/io/input_error.hpp"
#include "lib/io/input_limits.hpp"
#include "python/src/bindings.hpp"
#include "python/src/convert.hpp"

namespace py = pybind11;

namespace eigenhand::python {
namespace {

constexpr const char* kArrays = "Pool.from_arrays";

[[noreturn]] void fail(const std::string& what) { throw io::InputError(kArrays, 0, what); }

// Flat contact arrays of a pool, in grasp order.
std::size_t contact_total(const pool::Pool& p) {
  std::size_t n = 0;
  for (const auto& g : p.grasps) n += g.contacts.size();
  return n;
}

Eigen::VectorXi contact_offsets(const pool::Pool& p) {
  Eigen::VectorXi o(p.grasps.size() + 1);
  o[0] = 0;
  for (std::size_t i = 0; i < p.grasps.size(); ++i) o[i + 1] = o[i] + static_cast<int>(p.grasps[i].contacts.size());
  return o;
}

template <class F>
Eigen::MatrixX3d contact_rows(const pool::Pool& p, F field) {
  Eigen::MatrixX3d r(contact_total(p), 3);
  Eigen::Index k = 0;
  for (const auto& g : p.grasps)
    for (const auto& c : g.contacts) r.row(k++) = field(c).transpose();
  return r;
}

template <class F>
Eigen::VectorXd contact_values(const pool::Pool& p, F field) {
  Eigen::VectorXd r(contact_total(p));
  Eigen::Index k = 0;
  for (const auto& g : p.grasps)
    for (const auto& c : g.contacts) r[k++] = field(c);
  return r;
}

// Postures (g, dofs): an array, or a dict joint name -> (g,) values.
Eigen::MatrixXd posture_argument(const model::HandModel& d, const py::object& joints) {
  if (py::isinstance<py::dict>(joints)) {
    const auto dict = joints.cast<py::dict>();
    Eigen::Index rows = -1;
    Eigen::MatrixXd q;
    std::vector<char> seen(d.dofs(), 0);
    for (const auto& [key, value] : dict) {
      const std::string name = key.cast<std::string>();
      const int j = d.joint_index(name);
      if (j < 0) fail("joints: design '" + d.name + "' has no joint '" + name + "'");
      if (d.joints[j].dof < 0) fail("joints: joint '" + name + "' has no coordinate of its own (fixed or mimic): drop it");
      const Eigen::VectorXd v = value.cast<Eigen::VectorXd>();
      if (rows < 0) rows = v.size(), q = Eigen::MatrixXd::Zero(rows, d.dofs());
      if (v.size() != rows) fail("joints: '" + name + "' has " + std::to_string(v.size()) + " values, another joint " + std::to_string(rows));
      q.col(d.joints[j].dof) = v;
      seen[d.joints[j].dof] = 1;
    }
    for (int k = 0; k < d.dofs(); ++k)
      if (!seen[k]) fail("joints: missing joint '" + d.joints[d.dof_joints[k]].name + "' (give every joint of the design)");
    return q;
  }
  const Eigen::MatrixXd q = joints.cast<Eigen::MatrixXd>();
  if (q.cols() != d.dofs())
    fail("joints: an array of shape (grasps, " + std::to_string(d.dofs()) + ") is needed (joints in Design.joint_names order), got " +
         std::to_string(q.cols()) + " columns");
  return q;
}

std::vector<int> link_argument(const model::HandModel& d, const py::object& links, std::size_t n) {
  std::vector<int> out;
  for (const auto& item : links.cast<py::sequence>()) {
    int l = -1;
    if (py::isinstance<py::str>(item)) {
      l = d.link_index(item.cast<std::string>());
      if (l < 0) fail("links: design '" + d.name + "' has no link '" + item.cast<std::string>() + "'");
    } else {
      l = item.cast<int>();
      if (l < 0 || l >= static_cast<int>(d.links.size()))
        fail("links: index " + std::to_string(l) + " is outside [0, " + std::to_string(d.links.size()) + ")");
    }
    out.push_back(l);
  }
  if (out.size() != n) fail("links: " + std::to_string(out.size()) + " given for " + std::to_string(n) + " contacts");
  return out;
}

Eigen::VectorXd per_contact(const py::object& v, std::size_t n, const char* name) {
  if (py::isinstance<py::float_>(v) || py::isinstance<py::int_>(v)) return Eigen::VectorXd::Constant(n, v.cast<double>());
  const Eigen::VectorXd r = v.cast<Eigen::VectorXd>();
  if (static_cast<std::size_t>(r.size()) != n)
    fail(std::string(name) + ": " + std::to_string(r.size()) + " values for " + std::to_string(n) + " contacts");
  return r;
}

std::vector<model::ContactModel> model_argument(const model::HandModel& d, const py::object& v, std::size_t n) {
  std::vector<std::string> names;
  if (v.is_none()) return std::vector<model::ContactModel>(n, d.contact_model);
  if (py::isinstance<py::str>(v)) names.assign(n, v.cast<std::string>());
  else names = v.cast<std::vector<std::string>>();
  if (names.size() != n) fail("model: " + std::to_string(names.size()) + " given for " + std::to_string(n) + " contacts");
  std::vector<model::ContactModel> out(n);
  for (std::size_t i = 0; i < n; ++i)
    if (!model::contact_model_from_string(names[i], &out[i])) fail("model: expected pcwf or soft, got '" + names[i] + "'");
  return out;
}

Eigen::MatrixX3d rows3(const py::object& v, std::size_t n, const char* name) {
  const Eigen::MatrixXd r = v.cast<Eigen::MatrixXd>();
  if (r.cols() != 3 || static_cast<std::size_t>(r.rows()) != n)
    fail(std::string(name) + ": shape (" + std::to_string(n) + ", 3) needed, got (" + std::to_string(r.rows()) + ", " +
         std::to_string(r.cols()) + ")");
  return r;
}

PoolHolder from_arrays(const DesignPtr& design, const py::object& joints, const py::object& offsets_arg, const py::object& links,
                       const py::object& positions, const py::object& normals, const py::object& friction,
                       const py::object& model_arg, const py::object& torsion, const py::object& ids,
                       const py::object& objects, const py::object& origins, int friction_edges) {
  const model::HandModel& d = *design;
  const Eigen::MatrixXd q = posture_argument(d, joints);
  const std::size_t g = static_cast<std::size_t>(q.rows());
  const Eigen::VectorXi offsets = offsets_arg.cast<Eigen::VectorXi>();
  if (static_cast<std::size_t>(offsets.size()) != g + 1 || offsets[0] != 0)
    fail("contact_offsets: " + std::to_string(g + 1) + " values starting at 0 needed (grasp i has contacts offsets[i]..offsets[i+1])");
  for (std::size_t i = 0; i < g; ++i)
    if (offsets[i + 1] < offsets[i]) fail("contact_offsets: decreasing at grasp " + std::to_string(i));
  const std::size_t n = static_cast<std::size_t>(offsets[g]);
  const std::vector<int> link = link_argument(d, links, n);
  const Eigen::MatrixX3d pos = rows3(positions, n, "positions"), nor = rows3(normals, n, "normals");
  const Eigen::VectorXd mu = per_contact(friction, n, "friction"), ez = per_contact(torsion, n, "torsion");
  const std::vector<model::ContactModel> models = model_argument(d, model_arg, n);
  std::vector<std::string> id = ids.is_none() ? std::vector<std::string>{} : ids.cast<std::vector<std::string>>();
  std::vector<std::string> object = objects.is_none() ? std::vector<std::string>{} : objects.cast<std::vector<std::string>>();
  if (!ids.is_none() && id.size() != g) fail("ids: " + std::to_string(id.size()) + " given for " + std::to_string(g) + " grasps");
  if (!objects.is_none() && object.size() != g) fail("objects: " + std::to_string(object.size()) + " given for " + std::to_string(g) + " grasps");
  Eigen::MatrixX3d origin = Eigen::MatrixX3d::Zero(g, 3);
  if (!origins.is_none()) origin = rows3(origins, g, "object_origins");
  if (friction_edges < 3 || friction_edges > 64) fail("friction_edges: " + std::to_string(friction_edges) + " is outside [3, 64]");
  if (g > io::limits::kMaxGraspsPerPool) fail("more than " + std::to_string(io::limits::kMaxGraspsPerPool) + " grasps");

  PoolHolder h{design, {}};
  h.pool.file = kArrays;
  h.pool.design = d.name;
  h.pool.friction_edges = friction_edges;
  h.pool.grasps.resize(g);
  std::set<std::string> unique;
  const double bound = io::limits::kMaxPositionMetres;
  for (std::size_t i = 0; i < g; ++i) {
    pool::Grasp& out = h.pool.grasps[i];
    out.id = id.empty() ? "g" + std::to_string(i) : id[i];
    out.object = object.empty() ? "object" : object[i];
    const std::string where = "grasp " + std::to_string(i) + " ('" + out.id + "'): ";
    if (!unique.insert(out.id).second) fail(where + "id: duplicate id (ids must be unique)");
    out.q = q.row(i).transpose();
    for (int k = 0; k < d.dofs(); ++k) {
      const auto& jt = d.joints[d.dof_joints[k]];
      if (!(out.q[k] >= jt.lower - 1e-9 && out.q[k] <= jt.upper + 1e-9))
        fail(where + "joints: joint '" + jt.name + "' value " + std::to_string(out.q[k]) + " is outside its limits [" +
             std::to_string(jt.lower) + ", " + std::to_string(jt.upper) + "]");
    }
    out.object_origin = origin.row(i).transpose();
    if (!(out.object_origin.cwiseAbs().maxCoeff() <= bound)) fail(where + "object_origins: each coordinate must lie in [-10, 10] m");
    const std::size_t count = static_cast<std::size_t>(offsets[i + 1] - offsets[i]);
    if (count > io::limits::kMaxContactsPerGrasp) fail(where + "more than " + std::to_string(io::limits::kMaxContactsPerGrasp) + " contacts");
    for (int c = offsets[i]; c < offsets[i + 1]; ++c) {
      const std::string at = where + "contact " + std::to_string(c) + ": ";
      pool::Contact k;
      k.link = link[c];
      k.position = pos.row(c).transpose();
      k.normal = nor.row(c).transpose();
      k.friction = mu[c];
      k.model = models[c];
      k.torsion = k.model == model::ContactModel::soft ? ez[c] : 0.0;
      if (!(k.position.cwiseAbs().maxCoeff() <= bound)) fail(at + "positions: each coordinate must lie in [-10, 10] m");
      if (!(std::abs(k.normal.norm() - 1.0) <= 1e-6)) fail(at + "normals: not a unit vector (norm " + std::to_string(k.normal.norm()) + ")");
      if (!(k.friction >= 0 && k.friction <= io::limits::kMaxFriction)) fail(at + "friction: " + std::to_string(k.friction) + " is outside [0, 10]");
      if (!(k.torsion >= 0 && k.torsion <= io::limits::kMaxTorsionMetres)) fail(at + "torsion: " + std::to_string(k.torsion) + " m is outside [0, 1]");
      out.contacts.push_back(k);
    }
  }
  return h;
}

}  // namespace

void bind_pool(py::module_& m) {
  py::class_<PoolHolder, std::shared_ptr<PoolHolder>>(m, "Pool", "Grasps of one design: postures and contacts (eigenhand-pool/1), checked.")
      .def_static("from_arrays", &from_arrays, py::arg("design"), py::arg("joints"), py::arg("contact_offsets"),
                  py::arg("links"), py::arg("positions"), py::arg("normals"), py::arg("friction"),
                  py::arg("model") = py::none(), py::arg("torsion") = 0.0, py::arg("ids") = py::none(),
                  py::arg("objects") = py::none(), py::arg("object_origins") = py::none(), py::arg("friction_edges") = 8,
                  "A pool from arrays, checked as load_pool checks a file (no geometry check).\n"
                  "joints: (grasps, dofs) float64 in Design.joint_names order, or dict joint name -> (grasps,) values, rad.\n"
                  "contact_offsets: (grasps+1,) int: grasp i has contacts offsets[i]..offsets[i+1]-1.\n"
                  "links: link names or indices per contact; positions, normals: (contacts, 3) in the link's frame, m and unit;\n"
                  "friction: (contacts,) or one value; model: 'soft' | 'pcwf' (one or per contact; None: the design's);\n"
                  "torsion: soft contacts' e_z, m (one or per contact); ids, objects: per grasp (default g0.., 'object');\n"
                  "object_origins: (grasps, 3) base frame, m (default 0). Raises eigenhand.InputError.")
      .def_property_readonly("file", [](const PoolHolder& h) { return h.pool.file; })
      .def_property_readonly("design_name", [](const PoolHolder& h) { return h.pool.design; })
      .def_property_readonly("friction_edges", [](const PoolHolder& h) { return h.pool.friction_edges; })
      .def_property_readonly("warnings", [](const PoolHolder& h) { return h.pool.warnings; })
      .def("__len__", [](const PoolHolder& h) { return h.pool.grasps.size(); })
      .def_property_readonly("ids", [](const PoolHolder& h) {
        std::vector<std::string> v;
        for (const auto& g : h.pool.grasps) v.push_back(g.id);
        return v;
      })
      .def_property_readonly("objects", [](const PoolHolder& h) {
        std::vector<std::string> v;
        for (const auto& g : h.pool.grasps) v.push_back(g.object);
        return v;
      }, "per grasp, the object label")
      .def_property_readonly("postures", [](const PoolHolder& h) {
        Eigen::MatrixXd q(h.pool.grasps.size(), h.design->dofs());
        for (std::size_t i = 0; i < h.pool.grasps.size(); ++i) q.row(i) = h.pool.grasps[i].q.transpose();
        return q;
      }, "(grasps, dofs) float64, rad (or m), Design.joint_names order")
      .def_property_readonly("object_origins", [](const PoolHolder& h) {
        Eigen::MatrixX3d o(h.pool.grasps.size(), 3);
        for (std::size_t i = 0; i < h.pool.grasps.size(); ++i) o.row(i) = h.pool.grasps[i].object_origin.transpose();
        return o;
      }, "(grasps, 3) float64, base frame, m")
      .def_property_readonly("contact_offsets", [](const PoolHolder& h) { return contact_offsets(h.pool); },
                             "(grasps+1,) int32: grasp i has contacts offsets[i]..offsets[i+1]-1")
      .def_property_readonly("contact_links", [](const PoolHolder& h) {
        std::vector<std::string> v;
        for (const auto& g : h.pool.grasps)
          for (const auto& c : g.contacts) v.push_back(h.design->links[c.link].name);
        return v;
      })
      .def_property_readonly("contact_positions", [](const PoolHolder& h) { return contact_rows(h.pool, [](const pool::Contact& c) { return c.position; }); },
                             "(contacts, 3) float64, link frame, m")
      .def_property_readonly("contact_normals", [](const PoolHolder& h) { return contact_rows(h.pool, [](const pool::Contact& c) { return c.normal; }); },
                             "(contacts, 3) float64, link frame, unit")
      .def_property_readonly("contact_friction", [](const PoolHolder& h) { return contact_values(h.pool, [](const pool::Contact& c) { return c.friction; }); })
      .def_property_readonly("contact_torsion", [](const PoolHolder& h) { return contact_values(h.pool, [](const pool::Contact& c) { return c.torsion; }); },
                             "(contacts,) float64, m (0 for pcwf)")
      .def_property_readonly("contact_models", [](const PoolHolder& h) {
        std::vector<std::string> v;
        for (const auto& g : h.pool.grasps)
          for (const auto& c : g.contacts) v.push_back(model::to_string(c.model));
        return v;
      })
      .def("__repr__", [](const PoolHolder& h) {
        return "<eigenhand.Pool " + h.pool.file + ": " + std::to_string(h.pool.grasps.size()) + " grasps, " +
               std::to_string(contact_total(h.pool)) + " contacts, design " + h.pool.design + ">";
      });

  m.def("load_pool",
        [](const py::object& path, const DesignPtr& design, bool geometry_check) {
          const std::string file = path_argument(path);
          pool::PoolLoadOptions o;
          o.check_geometry = geometry_check;
          py::gil_scoped_release unlocked;
          return PoolHolder{design, pool::load_pool(file, *design, o)};
        },
        py::arg("path"), py::arg("design"), py::arg("geometry_check") = true,
        "Reads an eigenhand-pool/1 file for `design`. geometry_check: check every contact against its link's\n"
        "collision geometry (the CLI's default; --no-geometry-check turns it off). Raises eigenhand.InputError.");
}

}  // namespace eigenhand::python
