#pragma once
// A conflict resolver or a smoother written in Python:
// taut.plan(..., resolver=obj) runs obj as the pipeline's last stage (type
// "python_resolver"), taut.plan(..., smoother=obj) in the place of its
// smoother (type "python_smoother"). obj may have configure(params) (called
// once with a dict) and must have resolve(problem, plan, deadline) or
// smooth(problem, plan, deadline), the C++ interfaces' calls: problem has
// grid, starts, goals (N, 2) and radii (N,); plan has raw ((T+1, N, 2)) and
// trajectories (the current list of (k, 3) arrays of t, x, y); deadline is
// the seconds left. It returns the new trajectories (same shapes) or None to
// keep them. The pipeline's validator checks the result as it checks any
// stage's; a Python exception is a plugin error naming it.
#include <pybind11/pybind11.h>

#include <memory>
#include <vector>

#include "taut/plugin/conflict_resolver.hpp"
#include "taut/plugin/smoother.hpp"
#include "taut/runtime/registry.hpp"

namespace taut::python {

// Trajectories as Python sees them: a list of (k, 3) float arrays of t, x, y.
pybind11::list trajectory_list(const std::vector<Trajectory>& trajectories);

enum class StageKind { Resolver, Smoother };

// Registers the stage's type in `registry`; instances created on this thread
// while `scope` lives call `obj` (which the caller keeps alive).
class PythonStageScope {
 public:
  PythonStageScope(Registry& registry, StageKind kind, PyObject* obj, PyObject* params);
  ~PythonStageScope();

 private:
  StageKind kind_;
};

// A new, configured instance calling `obj` (for the contract suites).
std::shared_ptr<ConflictResolver> make_python_resolver(PyObject* obj, PyObject* params);
std::shared_ptr<Smoother> make_python_smoother(PyObject* obj, PyObject* params);

}  // namespace taut::python
