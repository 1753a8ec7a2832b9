// taut.plan, taut.Plan, taut.load_plan and taut.validate.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <atomic>
#include <memory>
#include <optional>

#include "bindings.hpp"
#include "errors.hpp"
#include "interruptible.hpp"
#include "py_plan.hpp"
#include "python_stage.hpp"
#include "svg.hpp"
#include "taut/core/any_angle_bound.hpp"
#include "taut/core/validator.hpp"
#include "taut/io/plan_file.hpp"
#include "taut/runtime/pipeline.hpp"
#include "to_plan_file.hpp"

namespace py = pybind11;

namespace taut::python {

namespace {

using IntArray = py::array_t<std::int64_t, py::array::c_style | py::array::forcecast>;

std::vector<CellId> cells_of(const Grid& grid, const py::array& a, const char* what, std::size_t n) {
  const IntArray xy = IntArray::ensure(a);
  if (!xy || xy.ndim() != 2 || xy.shape(1) != 2)
    raise(Code::InputError, std::string(what) + ": expected an (N, 2) integer array of (x, y)");
  if (n != static_cast<std::size_t>(xy.shape(0)))
    raise(Code::InputError, "starts has " + std::to_string(n) + " rows, goals " + std::to_string(xy.shape(0)));
  std::vector<CellId> cells;
  const auto v = xy.unchecked<2>();
  for (py::ssize_t i = 0; i < xy.shape(0); ++i) {
    const auto x = v(i, 0), y = v(i, 1);
    cells.push_back(grid.in_bounds(static_cast<int>(x), static_cast<int>(y)) && x == int(x) && y == int(y)
                        ? grid.id(static_cast<int>(x), static_cast<int>(y))
                        : kNoCell);
  }
  return cells;
}

// config: a TOML file (is_path) or TOML text named `source`.
PyPlan plan(std::shared_ptr<Grid> grid, const py::array& starts, const py::array& goals,
            const std::string& config, bool is_path, const std::string& source, std::optional<double> radius,
            std::optional<double> time_limit, std::uint64_t seed, const std::vector<std::string>& plugin_dirs,
            const py::object& resolver, const py::object& resolver_params, const py::object& smoother,
            const py::object& smoother_params, const std::string& with_python, const std::string& map_path) {
  const IntArray s = IntArray::ensure(starts);
  const std::size_t n = s && s.ndim() == 2 ? static_cast<std::size_t>(s.shape(0)) : 0;
  Query q;
  q.starts = cells_of(*grid, starts, "starts", n);
  q.goals = cells_of(*grid, goals, "goals", n);
  PyPlan out;
  out.grid = grid;
  std::atomic<bool> cancel{false};
  run_interruptible(cancel, [&] {
    Registry registry;
    for (const std::string& d : plugin_dirs) registry.add_search_path(d);
    Pipeline pipeline = is_path ? Pipeline::from_file(config, registry)
                                : Pipeline::from_string(config, source, registry);
    // With a Python resolver or smoother: the config as given was checked
    // above (its errors name its own lines); the pipeline run is the config
    // with the Python stages in it (`with_python`).
    std::optional<PythonStageScope> resolver_scope, smoother_scope;
    if (!resolver.is_none()) resolver_scope.emplace(registry, StageKind::Resolver, resolver.ptr(), resolver_params.ptr());
    if (!smoother.is_none()) smoother_scope.emplace(registry, StageKind::Smoother, smoother.ptr(), smoother_params.ptr());
    if (resolver_scope || smoother_scope) pipeline = Pipeline::from_string(with_python, source, registry);
    if (time_limit) pipeline.set_time_limit(*time_limit);
    const double r = radius.value_or(pipeline.settings().radius);
    if (!(r > 0.0 && r < 0.5)) throw Error(Code::UsageError, "plan: radius must be in (0, 0.5)");
    for (std::size_t i = 0; i < n; ++i) q.agents.push_back({static_cast<int>(i), r});
    q.seed = seed;
    const Deadline deadline = pipeline.deadline(&cancel);
    const PipelineResult res = pipeline.run(*grid, q, deadline);
    out.status = res.status;
    out.raw = res.raw;
    out.file = cli::to_plan_file(*grid, map_path, q, res);  // "": grid->name
  });
  // No solution and an invalid plan are answers (Plan.solved is False);
  // everything else is an error.
  if (!out.status.ok() && out.status.code != Code::NoSolution && out.status.code != Code::InvalidPlan)
    raise(out.status.code, out.status.describe());
  return out;
}

py::array_t<std::int64_t> raw_array(const PyPlan& p) {
  const std::size_t steps = p.raw.configs.size(), n = p.file.agents.size();
  py::array_t<std::int64_t> a({static_cast<py::ssize_t>(steps), static_cast<py::ssize_t>(n), py::ssize_t(2)});
  auto v = a.mutable_unchecked<3>();
  for (std::size_t k = 0; k < steps; ++k)
    for (std::size_t i = 0; i < n; ++i) {
      const CellId c = p.raw.configs[k][i];
      v(k, i, 0) = c % p.file.width, v(k, i, 1) = c / p.file.width;
    }
  return a;
}

py::list trajectory_arrays(const PyPlan& p) { return trajectory_list(p.file.trajectories); }

py::dict stats_dict(const PyPlan& p) {
  py::dict d;
  for (const auto& [k, v] : p.file.stats) d[py::str(k)] = v;
  py::dict t;
  for (const auto& [k, v] : p.file.timings_ms) t[py::str(k)] = v;
  d["timings_ms"] = t;
  return d;
}

double plan_length(const PyPlan& p) {
  double sum = 0.0;
  for (const Trajectory& t : p.file.trajectories) sum += t.length();
  return sum;
}

const Grid& grid_for(const PyPlan& p, const std::shared_ptr<Grid>& given) {
  if (given) {
    // As taut validate checks it: the size, then the hash the plan records.
    check_plan_map("the plan", p.file.width, p.file.height, p.file.map_hash, *given, "'" + given->name + "'");
    return *given;
  }
  if (!p.grid) raise(Code::UsageError, "this plan was read from a file: give its grid (grid=taut.load_map(...))");
  return *p.grid;
}

py::object lower_bound(const PyPlan& p, const std::shared_ptr<Grid>& given) {
  const Grid& g = grid_for(p, given);
  Query q;
  q.agents = p.file.agents;
  for (std::size_t i = 0; i < p.file.starts.size(); ++i)
    q.starts.push_back(g.id(p.file.starts[i])), q.goals.push_back(g.id(p.file.goals[i]));
  return py::float_(any_angle_lower_bound(g, q));
}

struct PyValidation {
  ValidationReport report;
};

PyValidation validate_plan(const PyPlan& p, const std::shared_ptr<Grid>& given, std::optional<double> radius) {
  const Grid& g = grid_for(p, given);
  std::vector<double> radii;
  for (const Agent& a : p.file.agents) radii.push_back(radius.value_or(a.radius));
  PyValidation v;
  {
    py::gil_scoped_release no_gil;
    v.report = validate(g, p.file.trajectories, radii);
  }
  return v;
}

// Trajectories checked as they are, for resolvers written in Python.
PyValidation validate_trajectories(const Grid& g, const py::sequence& trajectories, const py::array& radii) {
  std::vector<Trajectory> ts;
  for (std::size_t i = 0; i < trajectories.size(); ++i) {
    const auto a = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(trajectories[i]);
    if (!a || a.ndim() != 2 || a.shape(1) != 3)
      raise(Code::InputError, "validate: trajectory " + std::to_string(i) + " is not a (k, 3) array of t, x, y");
    Trajectory t;
    const auto v = a.unchecked<2>();
    for (py::ssize_t k = 0; k < a.shape(0); ++k) t.waypoints.push_back({v(k, 0), v(k, 1), v(k, 2)});
    ts.push_back(std::move(t));
  }
  const auto r = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(radii);
  if (!r || r.ndim() != 1 || static_cast<std::size_t>(r.shape(0)) != ts.size())
    raise(Code::InputError, "validate: radius must be a number or one per trajectory");
  std::vector<double> rs(r.data(), r.data() + r.shape(0));
  PyValidation v;
  py::gil_scoped_release no_gil;
  v.report = validate(g, ts, rs);
  return v;
}

}  // namespace

void bind_plan(py::module_& m) {
  py::class_<PyPlan>(m, "Plan", "A plan: trajectories, the grid plan, stats; solved says whether it is usable.")
      .def_property_readonly("solved", [](const PyPlan& p) { return p.file.solved; })
      .def_property_readonly("status", [](const PyPlan& p) { return p.status.ok() ? std::string("solved") : p.status.describe(); })
      .def_property_readonly("code", [](const PyPlan& p) { return static_cast<int>(p.status.code); })
      .def_property_readonly("stats", &stats_dict)
      .def_property_readonly("raw", &raw_array, "(T+1, N, 2) int64 array: agent i's cell (x, y) at step k")
      .def_property_readonly("trajectories", &trajectory_arrays, "list of (k, 3) float arrays of t, x, y")
      .def_property_readonly("length", &plan_length, "sum of the trajectories' lengths (cells)")
      .def_property_readonly("agents", [](const PyPlan& p) { return p.file.agents.size(); })
      .def_property_readonly("starts", [](const PyPlan& p) {
        std::vector<std::array<int, 2>> v;
        for (const Cell& c : p.file.starts) v.push_back({c.x, c.y});
        return py::array(py::cast(v)).attr("astype")("int64");
      })
      .def_property_readonly("goals", [](const PyPlan& p) {
        std::vector<std::array<int, 2>> v;
        for (const Cell& c : p.file.goals) v.push_back({c.x, c.y});
        return py::array(py::cast(v)).attr("astype")("int64");
      })
      .def_property_readonly("grid", [](const PyPlan& p) { return p.grid; })
      .def("lower_bound", &lower_bound, py::arg("grid") = nullptr,
           "the any-angle lower bound on the sum of lengths (cells)")
      .def("save", [](const PyPlan& p, const std::string& path, const std::string& units) {
        if (units != "cells" && units != "m") raise(Code::UsageError, "save: units must be \"cells\" or \"m\", got \"" + units + "\"");
        PlanFile f = p.file;
        if (units == "m") f.frame.recorded = f.frame.metres = true;
        else f.frame.metres = false;
        write_plan_file(f, path);
      }, py::arg("path"), py::arg("units") = "cells",
           "writes the taut-plan JSON file taut plan writes; units=\"m\": paths in metres in the map frame (--units m)")
      .def_property_readonly("frame", [](const PyPlan& p) -> py::object {
        if (!p.file.frame.recorded) return py::none();
        py::dict d;
        d["resolution"] = p.file.frame.resolution;
        d["origin"] = py::make_tuple(p.file.frame.origin_x, p.file.frame.origin_y);
        d["units"] = p.file.frame.metres ? "m" : "cells";
        return d;
      }, "the map's world frame the plan records (resolution, origin, the units the file was written in), or None")
      .def_property_readonly("map", [](const PyPlan& p) { return p.file.map; }, "the map the plan records")
      .def("_repr_svg_", [](const PyPlan& p) -> py::object {
        if (!p.grid) return py::none();  // read from a file: no grid to draw on
        return py::str(plan_svg(p, *p.grid));
      }, "the plan as taut render draws it (notebooks show it)")
      .def("svg", [](const PyPlan& p, const std::shared_ptr<Grid>& grid) { return plan_svg(p, grid_for(p, grid)); },
           py::arg("grid") = nullptr, "the SVG text of the plan on its grid (or on `grid`)")
      .def("__repr__", [](const PyPlan& p) {
        return "<taut.Plan " + std::to_string(p.file.agents.size()) + " agents, " +
               (p.file.solved ? "solved" : "not solved") + ">";
      });
  py::class_<PyValidation>(m, "Validation", "taut.validate's report")
      .def_property_readonly("ok", [](const PyValidation& v) { return v.report.ok(); })
      .def_property_readonly("collisions", [](const PyValidation& v) {
        py::list l;
        for (const PairConflict& c : v.report.conflicts) l.append(py::make_tuple(c.a, c.b, c.first_contact));
        return l;
      }, "list of (i, j, t): agents i < j first touch at time t")
      .def_property_readonly("obstacle_hits", [](const PyValidation& v) {
        py::list l;
        for (const ObstacleViolation& o : v.report.obstacles)
          l.append(py::make_tuple(o.agent, o.time, py::make_tuple(o.cell.x, o.cell.y)));
        return l;
      }, "list of (agent, t, (x, y)): the cell hit, (-1, -1) for the border")
      .def_property_readonly("malformed", [](const PyValidation& v) { return v.report.malformed; })
      .def("__bool__", [](const PyValidation& v) { return v.report.ok(); })
      .def("__repr__", [](const PyValidation& v) {
        return "<taut.Validation " + std::string(v.report.ok() ? "ok" : "failed") + ": " +
               std::to_string(v.report.conflicts.size()) + " collisions, " +
               std::to_string(v.report.obstacles.size()) + " obstacle hits>";
      });
  m.def("_plan", &plan, py::arg("grid"), py::arg("starts"), py::arg("goals"), py::arg("config"), py::arg("is_path"),
        py::arg("source"), py::arg("radius"), py::arg("time_limit"), py::arg("seed"), py::arg("plugin_dirs"),
        py::arg("resolver"), py::arg("resolver_params"), py::arg("smoother"), py::arg("smoother_params"),
        py::arg("with_python"), py::arg("map_path"));
  m.def("load_plan", [](const std::string& path) {
        PyPlan p;
        p.file = read_plan_file(path);
        return p;
      }, py::arg("path"), "a taut-plan JSON file (raw is empty: the file holds no grid plan)");
  m.def("_validate_trajectories", &validate_trajectories, py::arg("grid"), py::arg("trajectories"), py::arg("radii"));
  m.def("_validate", &validate_plan, py::arg("plan"), py::arg("grid") = nullptr, py::arg("radius") = py::none(),
        "the exact continuous-time disk check; grid defaults to the plan's");
}

}  // namespace taut::python
