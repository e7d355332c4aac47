// eigenhand.export_mjcf: a design, and optionally an object at a pose, as a
// MuJoCo 2.2 model (lib/validate/mjcf_export), as `eigenhand export` writes it.
#include <pybind11/eigen.h>
#include <pybind11/stl.h>

#include "lib/validate/mjcf_export.hpp"
#include "python/src/bindings.hpp"
#include "python/src/convert.hpp"

namespace py = pybind11;

namespace eigenhand::python {
namespace {

validate::MjcfExport export_mjcf(const DesignPtr& design, const py::object& path, const py::object& mesh, const Eigen::Vector3d& position,
                                 const Eigen::Vector3d& rpy, double density, double friction, const std::string& contact_model,
                                 double torsion, const Eigen::Vector3d& gravity, bool allow_open, double scale) {
  validate::MjcfSettings s;
  s.friction = friction;
  s.contact_model = contact_model;
  s.torsion = torsion;
  s.gravity = gravity;
  const std::string file = path.is_none() ? std::string() : path_argument(path);
  std::optional<validate::MjcfObject> object;
  if (!mesh.is_none()) {
    object.emplace();
    object->mesh = mesh_argument(mesh, allow_open, scale);
    object->density = density;
    object->pose.translation() = position;
    object->pose.linear() = (Eigen::AngleAxisd(rpy[2], Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(rpy[1], Eigen::Vector3d::UnitY()) *
                             Eigen::AngleAxisd(rpy[0], Eigen::Vector3d::UnitX()))
                                .toRotationMatrix();
  }
  py::gil_scoped_release unlocked;
  const validate::MjcfExport e = validate::export_mjcf(*design, design->parameter_values(), object ? &*object : nullptr, s);
  if (!file.empty()) validate::write_mjcf(e, file);
  return e;
}

}  // namespace

void bind_validate(py::module_& m) {
  using E = validate::MjcfExport;
  py::class_<E>(m, "MjcfExport", "A MuJoCo model (MJCF) of a design and, optionally, an object.")
      .def_readonly("xml", &E::xml, "the MJCF text")
      .def_property_readonly("files", [](const E& e) {
        py::dict d;
        for (const auto& [p, text] : e.files) d[py::str(p)] = text;
        return d;
      }, "relative path -> content of the mesh files beside the MJCF (none when meshes are inline)")
      .def_readonly("dof_joints", &E::dof_joints, "the MJCF joint of each dof")
      .def_readonly("actuator_motors", &E::actuator_motors, "per design actuator, the MJCF motors that carry its tension")
      .def_readonly("actuator_forces", &E::actuator_forces, "N")
      .def_readonly("start_q", &E::start_q, "(dofs,) float64: the keyframe 'start' posture, rad")
      .def_readonly("has_object", &E::has_object)
      .def_readonly("object_mass", &E::object_mass, "kg")
      .def_readonly("object_pieces", &E::object_pieces, "convex pieces of the object")
      .def_readonly("contact_model", &E::contact_model, "soft or pcwf, as exported")
      .def("to_dict", [](const E& e) {
        py::dict d;
        d["xml"] = e.xml;
        py::dict files;
        for (const auto& [p, text] : e.files) files[py::str(p)] = text;
        d["files"] = files;
        d["dof_joints"] = e.dof_joints;
        d["actuator_motors"] = e.actuator_motors;
        d["actuator_forces"] = e.actuator_forces;
        d["start_q"] = std::vector<double>(e.start_q.data(), e.start_q.data() + e.start_q.size());
        d["has_object"] = e.has_object;
        d["object_mass"] = e.object_mass;
        d["object_pieces"] = e.object_pieces;
        d["contact_model"] = e.contact_model;
        return d;
      })
      .def("__repr__", [](const E& e) {
        return "<eigenhand.MjcfExport " + std::to_string(e.xml.size()) + " characters, " + std::to_string(e.dof_joints.size()) +
               " joints" + (e.has_object ? ", object of " + std::to_string(e.object_pieces) + " pieces" : std::string()) + ">";
      });

  m.def("export_mjcf", &export_mjcf, py::arg("design"), py::arg("path") = py::none(), py::arg("mesh") = py::none(),
        py::arg("position") = Eigen::Vector3d::Zero(), py::arg("rpy") = Eigen::Vector3d::Zero(), py::arg("density") = 500.0,
        py::arg("friction") = 0.5, py::arg("contact_model") = "", py::arg("torsion") = 0.001,
        py::arg("gravity") = Eigen::Vector3d::Zero(), py::arg("allow_open") = false, py::arg("scale") = 1.0,
        "The design (and `mesh` at `position`, m, and `rpy`, rad, in the hand's base frame; density kg/m^3) as MJCF.\n"
        "friction, contact_model ('' = the design's, soft, pcwf), torsion (m): the contacts; gravity: m/s^2.\n"
        "path: also write the MJCF there (atomically). Raises eigenhand.InputError for an unreadable URDF or mesh.");
}

}  // namespace eigenhand::python
