// taut.testing.resolver_contract(obj): the C++ resolver contract suite
// (taut/testing/resolver_contract.hpp) run on a resolver written in Python.
#include <pybind11/pybind11.h>

#include <utility>

#include "bindings.hpp"
#include "python_resolver.hpp"
#include "taut/testing/resolver_contract.hpp"

namespace py = pybind11;

namespace taut::python {

namespace {

void resolver_contract(const py::object& resolver, const py::dict& params) {
  using namespace taut::testing;
  const ResolverFactory make = [r = resolver.ptr(), p = params.ptr()] { return make_python_resolver(r, p); };
  const std::pair<const char*, Violations (*)(const ResolverFactory&)> checks[] = {
      {"repairs", &check_resolver_repairs},
      {"speed limit", &check_resolver_speed_limit},
      {"keeps agents in no conflict", &check_resolver_keeps_agents_in_no_conflict},
      {"keeps conflict-free input", &check_resolver_keeps_conflict_free_input},
      {"keeps smoothing gain", &check_resolver_keeps_smoothing_gain},
      {"expired deadline", &check_resolver_expired_deadline},
      {"cancel flag", &check_resolver_cancel_flag},
      {"deterministic", &check_resolver_deterministic},
      {"reusable", &check_resolver_reusable}};
  for (const auto& [name, check] : checks) {
    Violations v;
    {
      py::gil_scoped_release no_gil;  // the resolver takes the GIL when it is called
      v = check(make);
    }
    if (!v.empty()) {
      PyErr_SetString(PyExc_AssertionError,
                      ("resolver contract, " + std::string(name) + ": " + v.front()).c_str());
      throw py::error_already_set();
    }
  }
}

}  // namespace

void bind_contract(py::module_& m) {
  m.def("_resolver_contract", &resolver_contract, py::arg("resolver"), py::arg("params"));
}

}  // namespace taut::python
