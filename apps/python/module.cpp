// The extension module behind the Python package `taut` (taut/__init__.py).
#include <pybind11/pybind11.h>

#include "bindings.hpp"
#include "errors.hpp"
#include "taut/version.hpp"

PYBIND11_MODULE(_taut, m) {
  m.attr("__version__") = TAUT_VERSION;
  m.doc() = "taut's planner, grids and plan files (use the package `taut`)";
  taut::python::register_errors(m);
  taut::python::bind_grid(m);
  taut::python::bind_plan(m);
  taut::python::bind_runner(m);
#ifdef TAUT_PYTHON_CONTRACTS
  taut::python::bind_contract(m);
#endif
}
