// The extension module eigenhand._eigenhand (python/eigenhand/__init__.py
// re-exports it): the exception that carries bad input, and each library
// module's bindings.
#include <pybind11/pybind11.h>

#include "lib/io/input_error.hpp"
#include "python/src/bindings.hpp"

namespace py = pybind11;

PYBIND11_MODULE(_eigenhand, m) {
  m.doc() = "eigenhand: quasistatic grasp analysis and design optimization of underactuated hands (C++ core)";

  // io::InputError -> eigenhand.InputError(ValueError), with the CLI's
  // message (FILE:LINE: reason) and the parts as attributes.
  static py::exception<eigenhand::io::InputError> input_error(m, "InputError", PyExc_ValueError);
  input_error.doc() = "Bad input: str(e) is 'FILE:LINE: reason' (or 'FILE: reason'); e.file, e.line (0: whole file), e.reason.";
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const eigenhand::io::InputError& e) {
      py::object instance = py::reinterpret_borrow<py::object>(input_error.ptr())(e.what());
      instance.attr("file") = e.file();
      instance.attr("line") = e.line();
      instance.attr("reason") = e.reason();
      PyErr_SetObject(input_error.ptr(), instance.ptr());
    }
  });

  eigenhand::python::bind_model(m);
  eigenhand::python::bind_pool(m);
  eigenhand::python::bind_analysis(m);
  eigenhand::python::bind_quality(m);
  eigenhand::python::bind_contact(m);
  eigenhand::python::bind_design(m);
  eigenhand::python::bind_stiffness(m);
  eigenhand::python::bind_sim(m);
  eigenhand::python::bind_sweep(m);
  eigenhand::python::bind_planner(m);
  eigenhand::python::bind_validate(m);
}
