// taut.Grid, taut.load_map and taut.load_scenario.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <memory>

#include "bindings.hpp"
#include "errors.hpp"
#include "svg.hpp"
#include "taut/io/instance.hpp"
#include "taut/io/map_file.hpp"
#include "taut/io/movingai.hpp"

namespace py = pybind11;

namespace taut::python {

namespace {

std::shared_ptr<Grid> grid_from_array(const py::array& occupied) {
  if (occupied.ndim() != 2)
    raise(Code::InputError, "Grid: expected a 2-D array (rows = y, columns = x), got " +
                                std::to_string(occupied.ndim()) + " dimensions");
  const auto bools = py::array_t<bool, py::array::c_style | py::array::forcecast>::ensure(occupied);
  if (!bools) raise(Code::InputError, "Grid: the array must be convertible to bool");
  const auto h = occupied.shape(0), w = occupied.shape(1);
  if (w < 1 || h < 1 || w * h > INT32_MAX)
    raise(Code::InputError, "Grid: a " + std::to_string(w) + "x" + std::to_string(h) + " grid is not allowed");
  auto g = std::make_shared<Grid>(static_cast<int>(w), static_cast<int>(h));
  const auto v = bools.unchecked<2>();
  for (py::ssize_t y = 0; y < h; ++y)
    for (py::ssize_t x = 0; x < w; ++x) g->set_blocked(static_cast<int>(x), static_cast<int>(y), v(y, x));
  g->name = "array";
  return g;
}

// A read-only (height, width) bool array of f(x, y).
template <typename F>
py::array_t<bool> cell_array(const Grid& g, F f) {
  py::array_t<bool> a({py::ssize_t(g.height()), py::ssize_t(g.width())});
  auto v = a.mutable_unchecked<2>();
  for (int y = 0; y < g.height(); ++y)
    for (int x = 0; x < g.width(); ++x) v(y, x) = f(x, y);
  a.attr("setflags")(py::arg("write") = false);
  return a;
}

UnknownCells unknown_of(const std::string& s) {
  if (s != "blocked" && s != "free") raise(Code::UsageError, "unknown must be \"blocked\" or \"free\", got \"" + s + "\"");
  return s == "free" ? UnknownCells::Free : UnknownCells::Blocked;
}

py::tuple load_scenario(const std::string& path, std::optional<int> agents) {
  const Scenario s = read_scenario(path);
  const std::size_t n = agents ? static_cast<std::size_t>(std::max(*agents, 0)) : s.entries.size();
  if (agents && *agents < 1) raise(Code::UsageError, "load_scenario: agents must be positive");
  if (n > s.entries.size())
    raise(Code::InputError, path + ": has " + std::to_string(s.entries.size()) + " entries, " +
                                std::to_string(n) + " agents asked for");
  py::array_t<std::int64_t> starts({static_cast<py::ssize_t>(n), py::ssize_t(2)});
  py::array_t<std::int64_t> goals({static_cast<py::ssize_t>(n), py::ssize_t(2)});
  auto st = starts.mutable_unchecked<2>();
  auto go = goals.mutable_unchecked<2>();
  for (std::size_t i = 0; i < n; ++i) {
    const ScenarioEntry& e = s.entries[i];
    st(i, 0) = e.start.x, st(i, 1) = e.start.y, go(i, 0) = e.goal.x, go(i, 1) = e.goal.y;
  }
  return py::make_tuple(starts, goals);
}

py::array_t<std::int64_t> xy_of(const Grid& g, const std::vector<CellId>& cells) {
  py::array_t<std::int64_t> a({static_cast<py::ssize_t>(cells.size()), py::ssize_t(2)});
  auto v = a.mutable_unchecked<2>();
  for (std::size_t i = 0; i < cells.size(); ++i) v(i, 0) = g.x_of(cells[i]), v(i, 1) = g.y_of(cells[i]);
  return a;
}

py::tuple random_pairs(const Grid& g, int agents, std::uint64_t seed) {
  if (agents < 1) raise(Code::UsageError, "random_query: agents must be positive");
  Query q;
  {
    py::gil_scoped_release no_gil;
    q = random_query(g, agents, 0.35, seed);
  }
  return py::make_tuple(xy_of(g, q.starts), xy_of(g, q.goals));
}

}  // namespace

void bind_grid(py::module_& m) {
  // dynamic_attr: load_map's grids carry `path`, the map as given, which
  // plans record (as taut plan records --map).
  py::class_<Grid, std::shared_ptr<Grid>>(m, "Grid", py::dynamic_attr(),
                                          "An occupancy grid: cell (x, y) is column x, row y.")
      .def(py::init(&grid_from_array), py::arg("occupied"),
           "From a 2-D bool array: rows = y, columns = x, True = blocked.")
      .def_property_readonly("width", &Grid::width)
      .def_property_readonly("height", &Grid::height)
      .def_property_readonly("name", [](const Grid& g) { return g.name; })
      .def_property_readonly(
          "blocked", [](const Grid& g) { return cell_array(g, [&](int x, int y) { return g.blocked(x, y); }); },
          "(height, width) bool array, True = blocked (read-only)")
      .def_property_readonly(
          "unknown",
          [](const Grid& g) { return cell_array(g, [&](int x, int y) { return g.unknown(x, y); }); },
          "(height, width) bool array: cells the map did not know (a ROS map's unknown; read-only)")
      .def_property_readonly("resolution", [](const Grid& g) { return g.frame.resolution; })
      .def_property_readonly("origin", [](const Grid& g) { return py::make_tuple(g.frame.origin_x, g.frame.origin_y); })
      .def("_repr_svg_", &grid_svg, "the grid as taut render draws it (notebooks show it)")
      .def("__repr__", [](const Grid& g) {
        return "<taut.Grid " + std::to_string(g.width()) + "x" + std::to_string(g.height()) + " '" + g.name + "'>";
      });
  m.def("load_map", [](const std::string& path, const std::string& unknown) {
        py::object grid = py::cast(std::make_shared<Grid>(read_map(path, unknown_of(unknown))));
        grid.attr("path") = path;
        return grid;
      }, py::arg("path"), py::arg("unknown") = "blocked",
      "A MovingAI .map or a ROS map_server .yaml; unknown: how a ROS map's unknown cells count.");
  m.def("random_query", &random_pairs, py::arg("grid"), py::arg("agents"), py::arg("seed") = 0,
        "(starts, goals): N distinct starts and N distinct goals in the grid's largest connected component, "
        "(N, 2) int64 arrays of (x, y), as taut plan --random N --seed S draws them.");
  m.def("largest_component", [](const Grid& g) { return xy_of(g, largest_component(g)); }, py::arg("grid"),
        "the cells of the largest 8-connected component (no corner cutting), (M, 2) int64 of (x, y): where "
        "every agent can go (random agents and tasks are drawn from it).");
  m.def("load_scenario", &load_scenario, py::arg("path"), py::arg("agents") = py::none(),
        "(starts, goals): (N, 2) int64 arrays of (x, y), the scenario's first N entries.");
}

}  // namespace taut::python
