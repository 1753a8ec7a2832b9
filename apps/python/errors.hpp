#pragma once
// taut.Error and its subclasses, one per taut::Code band member; a
// taut::Error thrown by the framework becomes the matching Python exception
// with the same one-line message.
#include <pybind11/pybind11.h>

#include "taut/core/status.hpp"

namespace taut::python {

void register_errors(pybind11::module_& m);
// Sets the Python error for `code` and `message` (the caller then throws
// pybind11::error_already_set).
[[noreturn]] void raise(Code code, const std::string& message);

}  // namespace taut::python
