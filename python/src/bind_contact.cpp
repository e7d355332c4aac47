// eigenhand.soft_finger: the soft-finger torsion coefficient e_z from the
// contact's geometry and materials (lib/contact/soft_finger, thesis ch. 7.3,
// App. C), with the inputs of `eigenhand contact`.
#include <pybind11/stl.h>

#include <array>
#include <optional>

#include "lib/contact/soft_finger.hpp"
#include "python/src/bindings.hpp"

namespace py = pybind11;

namespace eigenhand::python {
namespace {

contact::SoftFingerResult soft_finger(const std::string& model, double load, double friction,
                                      const std::array<double, 2>& finger_radii, const std::array<double, 2>& object_radii,
                                      double angle, std::optional<double> depth, std::optional<double> modulus,
                                      std::optional<double> finger_modulus, std::optional<double> finger_poisson,
                                      std::optional<double> object_modulus, std::optional<double> object_poisson,
                                      const std::string& formula) {
  contact::SoftFingerInput in;
  if (!contact::soft_model_from_string(model, &in.model)) throw std::invalid_argument("model: expected winkler or hertz, got '" + model + "'");
  if (!contact::torsion_formula_from_string(formula, &in.formula))
    throw std::invalid_argument("formula: expected thesis or exact, got '" + formula + "'");
  const bool winkler = in.model == contact::SoftModel::winkler;
  const bool has_winkler = depth || modulus;
  const bool has_hertz = finger_modulus || finger_poisson || object_modulus || object_poisson;
  if (winkler && has_hertz) throw std::invalid_argument("model winkler takes depth and modulus, not the Hertz materials");
  if (!winkler && has_winkler) throw std::invalid_argument("model hertz takes finger_/object_modulus and _poisson, not depth or modulus");
  if (winkler && !(depth && modulus)) throw std::invalid_argument("model winkler needs depth (m) and modulus (Pa)");
  if (!winkler && !(finger_modulus && finger_poisson && object_modulus && object_poisson))
    throw std::invalid_argument("model hertz needs finger_modulus, finger_poisson, object_modulus and object_poisson");
  in.load = load;
  in.friction = friction;
  in.angle = angle;
  in.finger_radii = finger_radii;
  in.object_radii = object_radii;
  if (winkler) {
    in.depth = *depth;
    in.modulus = *modulus;
  } else {
    in.finger_modulus = *finger_modulus;
    in.finger_poisson = *finger_poisson;
    in.object_modulus = *object_modulus;
    in.object_poisson = *object_poisson;
  }
  return contact::soft_finger_model(in);
}

}  // namespace

void bind_contact(py::module_& m) {
  using R = contact::SoftFingerResult;
  py::class_<R>(m, "SoftFingerResult", "A soft contact's ellipse and e_z (SI: m, N, Pa). Undefined fields are NaN.")
      .def_property_readonly("status", [](const R& r) { return std::string(contact::to_string(r.status)); },
                             "ok, invalid_input, flat_contact, line_contact, interpenetrating or out_of_range")
      .def_property_readonly("ok", &R::ok)
      .def_readonly("message", &R::message)
      .def_readonly("r_major", &R::r_major, "R', m")
      .def_readonly("r_minor", &R::r_minor, "R'', m")
      .def_readonly("a", &R::a, "contact ellipse semi-axis along R', m")
      .def_readonly("b", &R::b, "the other semi-axis, m")
      .def_readonly("approach", &R::approach, "Winkler: layer compression; Hertz: approach of distant points, m")
      .def_readonly("peak_pressure", &R::peak_pressure, "Pa")
      .def_readonly("effective_modulus", &R::effective_modulus, "Hertz E*, Pa (NaN for Winkler)")
      .def_readonly("torsion_thesis", &R::torsion_thesis, "e_z by the thesis' eq. 7.7 / 7.8, m")
      .def_readonly("torsion_exact", &R::torsion_exact, "e_z by the exact integral, m")
      .def_readonly("torsion", &R::torsion, "the e_z `formula` picks (the pool's `torsion`), m")
      .def("to_dict", [](const R& r) {
        py::dict d;
        d["status"] = contact::to_string(r.status);
        d["message"] = r.message;
        for (const auto& [k, v] : {std::pair<const char*, double>{"r_major", r.r_major}, {"r_minor", r.r_minor}, {"a", r.a},
                                   {"b", r.b}, {"approach", r.approach}, {"peak_pressure", r.peak_pressure},
                                   {"effective_modulus", r.effective_modulus}, {"torsion_thesis", r.torsion_thesis},
                                   {"torsion_exact", r.torsion_exact}, {"torsion", r.torsion}})
          d[k] = v;
        return d;
      })
      .def("__repr__", [](const R& r) {
        return "<eigenhand.SoftFingerResult " + std::string(contact::to_string(r.status)) + ": torsion " +
               py::repr(py::float_(r.torsion)).cast<std::string>() + " m>";
      });

  m.def("soft_finger", &soft_finger, py::arg("model"), py::arg("load"), py::arg("friction"), py::arg("finger_radii"),
        py::arg("object_radii"), py::arg("angle") = 0.0, py::arg("depth") = py::none(), py::arg("modulus") = py::none(),
        py::arg("finger_modulus") = py::none(), py::arg("finger_poisson") = py::none(), py::arg("object_modulus") = py::none(),
        py::arg("object_poisson") = py::none(), py::arg("formula") = "thesis",
        "e_z of one soft contact (as `eigenhand contact`). model: winkler (depth h, m; modulus K, Pa) or hertz\n"
        "(finger_/object_modulus E, Pa, inf = rigid; finger_/object_poisson). load: normal force P, N; friction mu;\n"
        "finger_radii, object_radii: principal radii of curvature, m (inf = flat); angle between them, rad.\n"
        "formula: thesis (sqrt(ab)) or exact (ellipse mean radius). Out-of-domain values give a status, not an exception.");
}

}  // namespace eigenhand::python
