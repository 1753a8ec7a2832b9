#pragma once
// A conflict resolver written in Python: taut.plan(..., resolver=obj) runs
// obj as the pipeline's last stage (type "python_resolver"). obj may have
// configure(params) (called once with a dict) and must have
// resolve(problem, plan, deadline): problem has grid, starts, goals (N, 2)
// and radii (N,); plan has raw ((T+1, N, 2)) and trajectories (the current
// list of (k, 3) arrays of t, x, y); deadline is the seconds left. It returns
// the repaired trajectories (same shapes) or None to keep them. The
// pipeline's validator checks the result as it checks any stage's; a Python
// exception is a plugin error naming it.
#include <pybind11/pybind11.h>

#include <memory>

#include "taut/plugin/conflict_resolver.hpp"
#include "taut/runtime/registry.hpp"

namespace taut::python {

// Registers "python_resolver" in `registry`; instances created on this thread
// while `scope` lives call `resolver` (which the caller keeps alive).
class PythonResolverScope {
 public:
  PythonResolverScope(Registry& registry, PyObject* resolver, PyObject* params);
  ~PythonResolverScope();
};

// A new, configured instance calling `resolver` (for the contract suite).
std::shared_ptr<ConflictResolver> make_python_resolver(PyObject* resolver, PyObject* params);

}  // namespace taut::python
