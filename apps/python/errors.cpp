#include "errors.hpp"

#include <map>

namespace py = pybind11;

namespace taut::python {

namespace {

std::map<Code, PyObject*>& classes() {
  static std::map<Code, PyObject*> c;
  return c;
}

PyObject* base_class = nullptr;

}  // namespace

void raise(Code code, const std::string& message) {
  const auto it = classes().find(code);
  PyErr_SetString(it == classes().end() ? base_class : it->second, message.c_str());
  throw py::error_already_set();
}

void register_errors(py::module_& m) {
  base_class = PyErr_NewExceptionWithDoc("taut.Error", "Any error taut reports; .code is its exit code.",
                                         PyExc_RuntimeError, nullptr);
  m.attr("Error") = py::handle(base_class);
  const std::pair<Code, const char*> kinds[] = {
      {Code::NoSolution, "NoSolution"},   {Code::InvalidPlan, "InvalidPlan"},
      {Code::Timeout, "TimeLimit"},       {Code::Cancelled, "Cancelled"},
      {Code::OutOfMemory, "OutOfMemory"}, {Code::InputError, "InputError"},
      {Code::ConfigError, "ConfigError"}, {Code::PluginError, "PluginError"},
      {Code::UsageError, "UsageError"},   {Code::InternalError, "InternalError"}};
  for (const auto& [code, name] : kinds) {
    PyObject* cls = PyErr_NewException(("taut." + std::string(name)).c_str(), base_class, nullptr);
    py::handle(cls).attr("code") = static_cast<int>(code);
    m.attr(name) = py::handle(cls);
    classes()[code] = cls;
  }
  py::handle(base_class).attr("code") = static_cast<int>(Code::InternalError);
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const Error& e) {
      const auto it = classes().find(e.code());
      PyErr_SetString(it == classes().end() ? base_class : it->second, e.what());
    }
  });
}

}  // namespace taut::python
