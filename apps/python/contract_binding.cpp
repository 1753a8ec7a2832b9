// taut.testing.resolver_contract(obj) and smoother_contract(obj): the C++
// contract suites (taut/testing/*_contract.hpp) run on a stage written in
// Python.
#include <pybind11/pybind11.h>

#include <string>
#include <utility>
#include <vector>

#include "bindings.hpp"
#include "python_stage.hpp"
#include "taut/testing/resolver_contract.hpp"
#include "taut/testing/smoother_contract.hpp"

namespace py = pybind11;

namespace taut::python {

namespace {

using namespace taut::testing;

// Runs the checks in order; the first one that fails raises AssertionError
// "<suite> contract, <check>: <what went wrong>".
template <typename T>
void run_checks(const char* suite, const Factory<T>& make,
                const std::vector<std::pair<const char*, Violations (*)(const Factory<T>&)>>& checks) {
  for (const auto& [name, check] : checks) {
    Violations v;
    {
      py::gil_scoped_release no_gil;  // the stage takes the GIL when it is called
      v = check(make);
    }
    if (!v.empty()) {
      PyErr_SetString(PyExc_AssertionError,
                      (std::string(suite) + " contract, " + name + ": " + v.front()).c_str());
      throw py::error_already_set();
    }
  }
}

void resolver_contract(const py::object& resolver, const py::dict& params) {
  const ResolverFactory make = [r = resolver.ptr(), p = params.ptr()] { return make_python_resolver(r, p); };
  run_checks<ConflictResolver>("resolver", make,
                               {{"repairs", &check_resolver_repairs},
                                {"speed limit", &check_resolver_speed_limit},
                                {"keeps agents in no conflict", &check_resolver_keeps_agents_in_no_conflict},
                                {"keeps conflict-free input", &check_resolver_keeps_conflict_free_input},
                                {"keeps smoothing gain", &check_resolver_keeps_smoothing_gain},
                                {"expired deadline", &check_resolver_expired_deadline},
                                {"cancel flag", &check_resolver_cancel_flag},
                                {"deterministic", &check_resolver_deterministic},
                                {"reusable", &check_resolver_reusable}});
}

void smoother_contract(const py::object& smoother, const py::dict& params) {
  const SmootherFactory make = [s = smoother.ptr(), p = params.ptr()] { return make_python_smoother(s, p); };
  run_checks<Smoother>("smoother", make,
                       {{"never lengthens", &check_smoother_never_lengthens},
                        {"keeps endpoints and arrivals", &check_smoother_keeps_endpoints_and_arrivals},
                        {"stays clear of walls", &check_smoother_stays_clear_of_walls},
                        {"expired deadline", &check_smoother_expired_deadline},
                        {"deterministic", &check_smoother_deterministic}});
}

}  // namespace

void bind_contract(py::module_& m) {
  m.def("_resolver_contract", &resolver_contract, py::arg("resolver"), py::arg("params"));
  m.def("_smoother_contract", &smoother_contract, py::arg("smoother"), py::arg("params"));
}

}  // namespace taut::python
