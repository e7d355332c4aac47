// eigenhand.Design and load_design: a hand model (URDF + design YAML), read
// once and never changed (lib/model).
#include <pybind11/eigen.h>
#include <pybind11/stl.h>

#include "lib/model/design_loader.hpp"
#include "python/src/bindings.hpp"
#include "python/src/convert.hpp"

namespace py = pybind11;

namespace eigenhand::python {
namespace {

std::vector<std::string> dof_names(const model::HandModel& m) {
  std::vector<std::string> names;
  for (int j : m.dof_joints) names.push_back(m.joints[j].name);
  return names;
}

Eigen::MatrixX2d joint_limits(const model::HandModel& m) {
  Eigen::MatrixX2d l(m.dofs(), 2);
  for (int d = 0; d < m.dofs(); ++d) l.row(d) << m.joints[m.dof_joints[d]].lower, m.joints[m.dof_joints[d]].upper;
  return l;
}

py::dict parameters(const model::HandModel& m, bool free_only) {
  py::dict d;
  for (const auto& p : m.parameters)
    if (!free_only || p.free) d[py::str(p.name)] = p.value;
  return d;
}

}  // namespace

void bind_model(py::module_& m) {
  py::class_<model::HandModel, std::shared_ptr<model::HandModel>>(m, "Design",
      "A hand design (URDF kinematics + eigenhand-design/1 YAML), as load_design read it. Immutable.")
      .def_readonly("name", &model::HandModel::name)
      .def_readonly("design_file", &model::HandModel::design_file, "the design YAML that was read")
      .def_readonly("urdf_file", &model::HandModel::urdf_file)
      .def_property_readonly("dofs", &model::HandModel::dofs, "number of joint coordinates (posture length)")
      .def_property_readonly("joint_names", &dof_names, "joint names in posture (dof) order")
      .def_property_readonly("link_names", [](const model::HandModel& d) {
        std::vector<std::string> n;
        for (const auto& l : d.links) n.push_back(l.name);
        return n;
      }, "link names; index 0 is the root (palm, base frame)")
      .def_property_readonly("actuator_names", [](const model::HandModel& d) {
        std::vector<std::string> n;
        for (const auto& a : d.actuators) n.push_back(a.name);
        return n;
      })
      .def_property_readonly("actuator_forces", [](const model::HandModel& d) {
        Eigen::VectorXd f(d.actuators.size());
        for (std::size_t i = 0; i < d.actuators.size(); ++i) f[i] = d.actuators[i].force;
        return f;
      }, "each actuator's default tension, N")
      .def_property_readonly("joint_limits", &joint_limits, "(dofs, 2) float64: lower, upper per joint, rad (or m)")
      .def_property_readonly("parameters", [](const model::HandModel& d) { return parameters(d, false); },
                             "every design parameter: name -> value (SI)")
      .def_property_readonly("free_parameters", [](const model::HandModel& d) { return parameters(d, true); },
                             "the parameters the design optimization may change: name -> value")
      .def_readonly("length_scale", &model::HandModel::length_scale, "rho, m: torques are divided by it in wrench norms")
      .def_readonly("stable_tolerance", &model::HandModel::stable_tolerance, "relative to the total normal force")
      .def_readonly("grasp_force", &model::HandModel::grasp_force, "total normal force per grasp in the design QP, N")
      .def_readonly("warnings", &model::HandModel::warnings, "FILE:LINE: text, what the loader accepted with a warning")
      .def("__repr__", [](const model::HandModel& d) {
        return "<eigenhand.Design " + d.name + ": " + std::to_string(d.dofs()) + " joints, " +
               std::to_string(d.links.size()) + " links, " + std::to_string(d.actuators.size()) + " actuator(s), " +
               std::to_string(d.parameters.size()) + " parameter(s)>";
      });

  m.def("load_design",
        [](const py::object& path, const std::map<std::string, double>& overrides, const std::vector<std::string>& package_path) {
          const std::string file = path_argument(path);
          model::DesignSettings s;
          s.package_path = package_path;
          py::gil_scoped_release unlocked;
          return std::make_shared<model::HandModel>(model::load_design(file, overrides, s));
        },
        py::arg("path"), py::arg("overrides") = std::map<std::string, double>{},
        py::arg("package_path") = std::vector<std::string>{},
        "Loads a design: its YAML file, or a folder holding exactly one design YAML.\n"
        "overrides: parameter name -> value (SI), replacing the file's values (as the CLI's --set).\n"
        "package_path: folders that resolve package://NAME/ mesh paths (then ROS_PACKAGE_PATH).\n"
        "Raises eigenhand.InputError (FILE:LINE: reason) on bad input.");
}

}  // namespace eigenhand::python
