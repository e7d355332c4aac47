// One registration function per library module (bind_*.cpp); module.cpp
// calls them in dependency order (a class must be registered before a
// function that takes or returns it).
#pragma once

#include <pybind11/pybind11.h>

namespace eigenhand::python {

void bind_model(pybind11::module_& m);
void bind_pool(pybind11::module_& m);
void bind_analysis(pybind11::module_& m);
void bind_quality(pybind11::module_& m);
void bind_contact(pybind11::module_& m);
void bind_design(pybind11::module_& m);
void bind_stiffness(pybind11::module_& m);
void bind_sim(pybind11::module_& m);
void bind_sweep(pybind11::module_& m);
void bind_planner(pybind11::module_& m);
void bind_validate(pybind11::module_& m);

}  // namespace eigenhand::python
