#include "python_stage.hpp"

#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <memory>
#include <string>

#include "taut/plugin/descriptor.hpp"
#include "taut/plugin/params.hpp"

namespace py = pybind11;

namespace taut::python {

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

namespace {

// The objects the descriptors' instances call, per kind (PythonStageScope).
thread_local PyObject* t_obj[2] = {nullptr, nullptr};
thread_local PyObject* t_params[2] = {nullptr, nullptr};

std::string python_error(const py::error_already_set& e) {
  return std::string(py::str(e.type().attr("__name__"))) + ": " + std::string(py::str(e.value()));
}

py::array_t<std::int64_t> xy_array(const Grid& g, const std::vector<CellId>& cells) {
  py::array_t<std::int64_t> a({static_cast<py::ssize_t>(cells.size()), py::ssize_t(2)});
  auto v = a.mutable_unchecked<2>();
  for (std::size_t i = 0; i < cells.size(); ++i) v(i, 0) = g.x_of(cells[i]), v(i, 1) = g.y_of(cells[i]);
  return a;
}

// The answer of `method` as trajectories, or a message saying what is wrong with it.
std::string read_trajectories(const py::handle& answer, std::size_t agents, const std::string& method,
                              std::vector<Trajectory>& out) {
  if (!py::isinstance<py::sequence>(answer)) return method + "() must return a list of (k, 3) arrays or None";
  const auto seq = answer.cast<py::sequence>();
  if (seq.size() != agents)
    return method + "() returned " + std::to_string(seq.size()) + " trajectories for " + std::to_string(agents) + " agents";
  std::vector<Trajectory> ts(agents);
  for (std::size_t i = 0; i < agents; ++i) {
    const auto a = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(seq[i]);
    if (!a || a.ndim() != 2 || a.shape(1) != 3) return method + "(): trajectory " + std::to_string(i) + " is not a (k, 3) array";
    const auto v = a.unchecked<2>();
    for (py::ssize_t k = 0; k < a.shape(0); ++k) ts[i].waypoints.push_back({v(k, 0), v(k, 1), v(k, 2)});
  }
  out = std::move(ts);
  return {};
}

// The calls of either kind: configure(params) and resolve() or smooth().
class PythonCall {
 public:
  PythonCall(PyObject* obj, PyObject* params, StageKind kind)
      : obj_(obj), params_(params), what_(kind == StageKind::Resolver ? "resolver" : "smoother"),
        method_(kind == StageKind::Resolver ? "resolve" : "smooth") {}

  Status configure() {
    py::gil_scoped_acquire gil;
    try {
      const py::handle obj(obj_);
      if (py::hasattr(obj, "configure")) obj.attr("configure")(py::handle(params_));
      if (!py::hasattr(obj, method_.c_str()))
        return Status::error(Code::PluginError, "the Python " + what_ + " has no " + method_ + "() method");
    } catch (const py::error_already_set& e) {
      return Status::error(Code::PluginError, "configure(): " + python_error(e));
    }
    return Status::success();
  }

  Status call(const Problem& problem, const DiscretePlan& raw, std::vector<Trajectory>& trajectories,
              const Deadline& deadline) {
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
      const py::object answer = py::handle(obj_).attr(method_.c_str())(prob, plan, deadline.remaining_seconds());
      if (answer.is_none()) return Status::success();
      if (const std::string why = read_trajectories(answer, trajectories.size(), method_, trajectories); !why.empty())
        return Status::error(Code::PluginError, why);
    } catch (const py::error_already_set& e) {
      return Status::error(Code::PluginError, method_ + "(): " + python_error(e));
    }
    return Status::success();
  }

 private:
  PyObject* obj_;  // kept alive by taut.plan's caller
  PyObject* params_;
  std::string what_, method_;
};

class PythonResolver : public ConflictResolver {
 public:
  PythonResolver(PyObject* obj, PyObject* params) : call_(obj, params, StageKind::Resolver) {}
  Status configure(const Params&) override { return call_.configure(); }
  Status resolve(const Problem& problem, const DiscretePlan& raw, std::vector<Trajectory>& trajectories, Stats&,
                 const Deadline& deadline) override {
    return call_.call(problem, raw, trajectories, deadline);
  }

 private:
  PythonCall call_;
};

class PythonSmoother : public Smoother {
 public:
  PythonSmoother(PyObject* obj, PyObject* params) : call_(obj, params, StageKind::Smoother) {}
  Status configure(const Params&) override { return call_.configure(); }
  Status smooth(const Problem& problem, const DiscretePlan& raw, std::vector<Trajectory>& trajectories, Stats&,
                const Deadline& deadline) override {
    return call_.call(problem, raw, trajectories, deadline);
  }

 private:
  PythonCall call_;
};

constexpr int kResolver = static_cast<int>(StageKind::Resolver), kSmoother = static_cast<int>(StageKind::Smoother);

const PluginDescriptor kDescriptors[2] = {
    {kPluginAbiVersion, TAUT_BUILD_FINGERPRINT, static_cast<int>(PluginKind::Resolver), "python_resolver",
     "a conflict resolver written in Python (taut.plan's resolver=)",
     []() -> Plugin* { return new PythonResolver(t_obj[kResolver], t_params[kResolver]); }},
    {kPluginAbiVersion, TAUT_BUILD_FINGERPRINT, static_cast<int>(PluginKind::Smoother), "python_smoother",
     "a smoother written in Python (taut.plan's smoother=)",
     []() -> Plugin* { return new PythonSmoother(t_obj[kSmoother], t_params[kSmoother]); }}};

template <typename T>
std::shared_ptr<T> configured(std::shared_ptr<T> stage) {
  if (const Status s = stage->configure(Params::from_toml("", "params")); !s.ok()) throw Error(s.code, s.message);
  return stage;
}

}  // namespace

PythonStageScope::PythonStageScope(Registry& registry, StageKind kind, PyObject* obj, PyObject* params) : kind_(kind) {
  const int k = static_cast<int>(kind);
  registry.add_builtin(kDescriptors[k]);
  t_obj[k] = obj;
  t_params[k] = params;
}

PythonStageScope::~PythonStageScope() {
  const int k = static_cast<int>(kind_);
  t_obj[k] = t_params[k] = nullptr;
}

std::shared_ptr<ConflictResolver> make_python_resolver(PyObject* obj, PyObject* params) {
  return configured<ConflictResolver>(std::make_shared<PythonResolver>(obj, params));
}

std::shared_ptr<Smoother> make_python_smoother(PyObject* obj, PyObject* params) {
  return configured<Smoother>(std::make_shared<PythonSmoother>(obj, params));
}

}  // namespace taut::python
