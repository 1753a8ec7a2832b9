#pragma once
// The parts of the _taut extension module, each registering its names.
#include <pybind11/pybind11.h>

namespace taut::python {

void bind_grid(pybind11::module_& m);
void bind_plan(pybind11::module_& m);

}  // namespace taut::python
