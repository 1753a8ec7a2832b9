#pragma once
// The parts of the _taut extension module, each registering its names.
#include <pybind11/pybind11.h>

namespace taut::python {

void bind_grid(pybind11::module_& m);
void bind_plan(pybind11::module_& m);
void bind_runner(pybind11::module_& m);
void bind_contract(pybind11::module_& m);  // only with taut::testing

}  // namespace taut::python
