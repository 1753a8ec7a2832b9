// taut._Runner: the lifelong runner stepped from Python (SteppedRun); the
// package's taut.Runner wraps it (task ids, run(steps, tasks=...)).
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <memory>

#include "bindings.hpp"
#include "errors.hpp"
#include "interruptible.hpp"
#include "py_plan.hpp"
#include "stepped_run.hpp"
#include "taut/io/plan_file.hpp"
#include "to_plan_file.hpp"

namespace py = pybind11;

namespace taut::python {

namespace {

using IntArray = py::array_t<std::int64_t, py::array::c_style | py::array::forcecast>;

// An (N, 2) array of (x, y) as cells (kNoCell outside the map).
std::vector<CellId> xy_cells(const Grid& grid, const py::handle& a, const std::string& what) {
  const IntArray xy = IntArray::ensure(a);
  if (!xy || xy.ndim() != 2 || xy.shape(1) != 2) raise(Code::InputError, what + ": expected an (N, 2) integer array of (x, y)");
  std::vector<CellId> cells;
  const auto v = xy.unchecked<2>();
  for (py::ssize_t i = 0; i < xy.shape(0); ++i)
    cells.push_back(grid.in_bounds(int(v(i, 0)), int(v(i, 1))) && v(i, 0) == int(v(i, 0)) && v(i, 1) == int(v(i, 1))
                        ? grid.id(int(v(i, 0)), int(v(i, 1)))
                        : kNoCell);
  return cells;
}

std::unique_ptr<SteppedRun> make_run(std::shared_ptr<Grid> grid, const py::array& starts, const std::string& config,
                                     std::uint64_t seed, std::int64_t steps, const std::vector<std::string>& dirs,
                                     bool record) {
  std::vector<CellId> cells = xy_cells(*grid, starts, "agents");
  if (cells.empty()) raise(Code::UsageError, "Runner: needs at least one agent");
  if (steps < 1 || steps > LifelongLimits::kMaxSteps)
    raise(Code::UsageError, "Runner: steps must be in [1, " + std::to_string(LifelongLimits::kMaxSteps) + "]");
  py::gil_scoped_release no_gil;  // reading the config scans the plugin folders
  Registry registry;
  for (const std::string& d : dirs) registry.add_search_path(d);
  register_python_tasks(registry);
  LifelongConfig c = load_lifelong_config(config, registry, {{"tasks", "type", std::string("python")}});
  return std::make_unique<SteppedRun>(std::move(c), std::move(grid), std::move(cells), seed, steps, record);
}

py::list step(SteppedRun& run, std::int64_t n) {
  run_interruptible(run.cancel_flag(), [&] { run.step(n); });
  static const char* kinds[] = {"assigned", "errand", "finished"};
  py::list out;
  for (const RunEvent& e : run.take_events()) {
    py::dict d;
    d["step"] = e.step;
    d["agent"] = e.agent;
    d["task_id"] = e.task;
    d["kind"] = kinds[e.kind];
    if (e.kind == RunEvent::Errand) d["errand"] = e.errand;
    out.append(d);
  }
  return out;
}

py::array_t<double> positions(SteppedRun& run) {
  const std::vector<CellId> cells = run.positions();
  const Grid& g = *run.grid();
  py::array_t<double> a({static_cast<py::ssize_t>(cells.size()), py::ssize_t(2)});
  auto v = a.mutable_unchecked<2>();
  for (std::size_t i = 0; i < cells.size(); ++i) v(i, 0) = g.x_of(cells[i]), v(i, 1) = g.y_of(cells[i]);
  return a;
}

py::dict stats_dict(SteppedRun& run) {
  const RunStats s = run.stats();
  py::dict d;
  const std::pair<const char*, std::int64_t> counts[] = {
      {"steps", s.steps},           {"tasks_released", s.tasks_released},
      {"tasks_finished", s.tasks_finished}, {"errands_finished", s.errands_finished},
      {"replans", s.replans},       {"stalls", s.stalls},
      {"escapes", s.escapes},       {"reassignments", s.reassignments},
      {"parking_moves", s.parking_moves}};
  for (const auto& [k, v] : counts) d[k] = v;
  d["planning_ms"] = s.planning_ms;
  d["cpu_ms"] = s.cpu_ms;
  py::dict stages;
  for (const auto& [k, v] : s.stage_ms) stages[py::str(k)] = v;
  d["stage_ms"] = stages;
  return d;
}

// The executed motion so far as a plan on the run's grid.
PyPlan executed(SteppedRun& run, const std::string& map) {
  PyPlan p;
  p.grid = run.grid();
  const Grid& g = *p.grid;
  p.file.map = map.empty() ? g.name : map;
  p.file.width = g.width();
  p.file.height = g.height();
  p.file.map_hash = map_hash(g);
  p.file.frame = cli::plan_frame(g, false);
  p.file.agents = run.agents();
  for (const CellId c : run.starts()) p.file.starts.push_back(g.cell(c));
  p.file.trajectories = run.executed();
  for (const CellId c : run.positions()) p.file.goals.push_back(g.cell(c));
  p.file.solved = true;
  const RunStats s = run.stats();
  p.file.stats["steps"] = double(s.steps);
  p.file.stats["tasks_finished"] = double(s.tasks_finished);
  return p;
}

}  // namespace

void bind_runner(py::module_& m) {
  py::class_<SteppedRun>(m, "_Runner")
      .def(py::init(&make_run), py::arg("grid"), py::arg("agents"), py::arg("config"), py::arg("seed"),
           py::arg("steps"), py::arg("plugin_dirs"), py::arg("record"))
      .def("add_task", [](SteppedRun& r, const py::array& errands) {
        return r.add_task(xy_cells(*r.grid(), errands, "add_task: errands"));
      }, py::arg("errands"))
      .def("step", &step, py::arg("n"))
      .def("close", [](SteppedRun& r) {
        py::gil_scoped_release no_gil;
        r.close();
      })
      .def_property_readonly("positions", &positions)
      .def_property_readonly("stats", &stats_dict)
      .def_property_readonly("time", &SteppedRun::steps_done)
      .def_property_readonly("length", &SteppedRun::length)
      .def_property_readonly("open_tasks", &SteppedRun::open_tasks)
      .def_property_readonly("finished", &SteppedRun::finished)
      .def_property_readonly("radius", &SteppedRun::radius)
      .def_property_readonly("grid", [](const SteppedRun& r) { return r.grid(); })
      .def("executed", &executed, py::arg("map"));
}

}  // namespace taut::python
