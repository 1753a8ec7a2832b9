#include "python_resolver.hpp"

#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <memory>

#include "taut/plugin/conflict_resolver.hpp"
#include "taut/plugin/descriptor.hpp"
#include "taut/plugin/params.hpp"

namespace py = pybind11;

namespace taut::python {

namespace {

thread_local PyObject* t_resolver = nullptr;
thread_local PyObject* t_params = nullptr;

std::string python_error(const py::error_already_set& e) {
  return std::string(py::str(e.type().attr("__name__"))) + ": " + std::string(py::str(e.value()));
}

py::array_t<std::int64_t> xy_array(const Grid& g, const std::vector<CellId>& cells) {
  py::array_t<std::int64_t> a({static_cast<py::ssize_t>(cells.size()), py::ssize_t(2)});
  auto v = a.mutable_unchecked<2>();
  for (std::size_t i = 0; i < cells.size(); ++i) v(i, 0) = g.x_of(cells[i]), v(i, 1) = g.y_of(cells[i]);
  return a;
}

py::list trajectory_list(const std::vector<Trajectory>& ts) {
  py::list out;
  for (const Trajectory& t : ts) {
    py::array_t<double> a({static_cast<py::ssize_t>(t.waypoints.size()), py::ssize_t(3)});
    auto v = a.mutable_unchecked<2>();
    for (std::size_t k = 0; k < t.waypoints.size(); ++k)
      v(k, 0) = t.waypoints[k].t, v(k, 1) = t.waypoints[k].x, v(k, 2) = t.waypoints[k].y;
    out.append(a);
  }
  return out;
}

// The resolver's answer as trajectories, or a message saying what is wrong with it.
std::string read_trajectories(const py::handle& answer, std::size_t agents, std::vector<Trajectory>& out) {
  if (!py::isinstance<py::sequence>(answer)) return "resolve() must return a list of (k, 3) arrays or None";
  const auto seq = answer.cast<py::sequence>();
  if (seq.size() != agents)
    return "resolve() returned " + std::to_string(seq.size()) + " trajectories for " + std::to_string(agents) + " agents";
  std::vector<Trajectory> ts(agents);
  for (std::size_t i = 0; i < agents; ++i) {
    const auto a = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(seq[i]);
    if (!a || a.ndim() != 2 || a.shape(1) != 3) return "resolve(): trajectory " + std::to_string(i) + " is not a (k, 3) array";
    const auto v = a.unchecked<2>();
    for (py::ssize_t k = 0; k < a.shape(0); ++k) ts[i].waypoints.push_back({v(k, 0), v(k, 1), v(k, 2)});
  }
  out = std::move(ts);
  return {};
}

class PythonResolver : public ConflictResolver {
 public:
  PythonResolver(PyObject* obj, PyObject* params) : obj_(obj), params_(params) {}

  Status configure(const Params&) override {
    py::gil_scoped_acquire gil;
    try {
      const py::handle obj(obj_);
      if (py::hasattr(obj, "configure")) obj.attr("configure")(py::handle(params_));
      if (!py::hasattr(obj, "resolve")) return Status::error(Code::PluginError, "the Python resolver has no resolve() method");
    } catch (const py::error_already_set& e) {
      return Status::error(Code::PluginError, "configure(): " + python_error(e));
    }
    return Status::success();
  }

  Status resolve(const Problem& problem, const DiscretePlan& raw, std::vector<Trajectory>& trajectories, Stats&,
                 const Deadline& deadline) override {
    py::gil_scoped_acquire gil;
    try {
      const Grid& g = problem.grid;
      const py::object ns = py::module_::import("types").attr("SimpleNamespace");
      std::vector<double> radii;
      for (const Agent& a : problem.query.agents) radii.push_back(a.radius);
      const py::object prob = ns(py::arg("grid") = std::make_shared<Grid>(g),
                                 py::arg("starts") = xy_array(g, problem.query.starts),
                                 py::arg("goals") = xy_array(g, problem.query.goals),
                                 py::arg("radii") = py::array(py::cast(radii)));
      py::array_t<std::int64_t> steps({static_cast<py::ssize_t>(raw.configs.size()),
                                       static_cast<py::ssize_t>(raw.agents()), py::ssize_t(2)});
      auto v = steps.mutable_unchecked<3>();
      for (std::size_t k = 0; k < raw.configs.size(); ++k)
        for (std::size_t i = 0; i < raw.agents(); ++i) v(k, i, 0) = g.x_of(raw.configs[k][i]), v(k, i, 1) = g.y_of(raw.configs[k][i]);
      const py::object plan = ns(py::arg("raw") = steps, py::arg("trajectories") = trajectory_list(trajectories));
      const py::object answer = py::handle(obj_).attr("resolve")(prob, plan, deadline.remaining_seconds());
      if (answer.is_none()) return Status::success();
      if (const std::string why = read_trajectories(answer, trajectories.size(), trajectories); !why.empty())
        return Status::error(Code::PluginError, why);
    } catch (const py::error_already_set& e) {
      return Status::error(Code::PluginError, "resolve(): " + python_error(e));
    }
    return Status::success();
  }

 private:
  PyObject* obj_;     // kept alive by taut.plan's caller
  PyObject* params_;
};

const PluginDescriptor kDescriptor = {
    kPluginAbiVersion, TAUT_BUILD_FINGERPRINT, static_cast<int>(PluginKind::Resolver), "python_resolver",
    "a conflict resolver written in Python (taut.plan's resolver=)",
    []() -> Plugin* { return new PythonResolver(t_resolver, t_params); }};

}  // namespace

PythonResolverScope::PythonResolverScope(Registry& registry, PyObject* resolver, PyObject* params) {
  registry.add_builtin(kDescriptor);
  t_resolver = resolver;
  t_params = params;
}

PythonResolverScope::~PythonResolverScope() { t_resolver = t_params = nullptr; }

std::shared_ptr<ConflictResolver> make_python_resolver(PyObject* resolver, PyObject* params) {
  auto r = std::make_shared<PythonResolver>(resolver, params);
  if (const Status s = r->configure(Params::from_toml("", "resolver_params")); !s.ok()) throw Error(s.code, s.message);
  return r;
}

}  // namespace taut::python
