// Validating a compact plan window by window, and converting it to the
// taut-plan JSON form in passes over groups of agents.
#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstring>
#include <filesystem>

#include <unistd.h>

#include "taut/core/status.hpp"
#include "taut/io/compact_plan.hpp"

#include "compact_plan_header.hpp"

#include <nlohmann/json.hpp>

namespace taut {

namespace {

// A window that does not start where the previous one left off, or whose
// trajectories do not start at the window's start time.
std::string join_problem(const std::vector<Trajectory>& window, double t0, double previous_end,
                         std::vector<Waypoint>& ends, std::size_t index) {
  if (t0 < previous_end - 1e-9)
    return "window " + std::to_string(index) + " starts at t=" + std::to_string(t0) +
           " before the previous one ended";
  for (std::size_t i = 0; i < window.size(); ++i) {
    const auto& w = window[i].waypoints;
    if (w.front().t != t0)
      return "window " + std::to_string(index) + ": agent " + std::to_string(i) +
             " does not start at the window's start";
    if (ends[i].t >= 0.0 && (w.front().x != ends[i].x || w.front().y != ends[i].y))
      return "window " + std::to_string(index) + ": agent " + std::to_string(i) +
             " does not start where the previous window left it";
    ends[i] = w.back();
  }
  return {};
}

// Where an agent ends, as a cell (a plan's goal).
Cell nearest_cell(const Waypoint& w) {
  return {static_cast<int>(std::lround(w.x)), static_cast<int>(std::lround(w.y))};
}

void append_number(std::string& out, double v) {
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  out.append(buf, r.ptr);
}

}  // namespace

CompactValidation validate_compact_plan(const Grid& grid, const std::string& path) {
  CompactPlanReader reader(path);
  const auto& h = reader.header();
  CompactValidation out;
  out.report.min_pair_clearance = std::numeric_limits<double>::infinity();
  check_plan_map(path, h.width, h.height, h.map_hash, grid, grid.name.empty() ? "the map" : grid.name);
  std::vector<double> radii;
  for (const Agent& a : h.agents) radii.push_back(a.radius);
  std::vector<Waypoint> ends(h.agents.size(), Waypoint{-1.0, 0.0, 0.0});
  for (std::size_t i = 0; i < ends.size(); ++i) {
    ends[i].x = h.starts[i].x;
    ends[i].y = h.starts[i].y;
    ends[i].t = 0.0;
  }
  double t0 = 0.0, previous_end = -1e300;
  std::vector<Trajectory> window;
  while (reader.next_window(t0, window)) {
    ++out.windows;
    if (out.problem.empty()) out.problem = join_problem(window, t0, previous_end, ends, out.windows);
    for (const Trajectory& t : window) previous_end = std::max(previous_end, t.end_time());
    const ValidationReport r = validate(grid, window, radii);
    out.report.conflicts.insert(out.report.conflicts.end(), r.conflicts.begin(), r.conflicts.end());
    out.report.obstacles.insert(out.report.obstacles.end(), r.obstacles.begin(), r.obstacles.end());
    out.report.malformed.insert(out.report.malformed.end(), r.malformed.begin(), r.malformed.end());
    out.report.min_pair_clearance = std::min(out.report.min_pair_clearance, r.min_pair_clearance);
  }
  return out;
}

PlanFile read_compact_plan(const std::string& path) {
  CompactPlanReader reader(path);
  const CompactPlanHeader& h = reader.header();
  PlanFile plan;
  plan.map = h.map;
  plan.width = h.width;
  plan.height = h.height;
  plan.map_hash = h.map_hash;
  plan.agents = h.agents;
  plan.starts = h.starts;
  plan.trajectories.resize(h.agents.size());
  double t0;
  std::vector<Trajectory> window;
  while (reader.next_window(t0, window))
    for (std::size_t i = 0; i < window.size(); ++i) {
      auto& p = plan.trajectories[i].waypoints;
      for (const Waypoint& w : window[i].waypoints) {
        if (!p.empty() && p.back().t == w.t && p.back().x == w.x && p.back().y == w.y) continue;
        if (!p.empty() && !(w.t > p.back().t))
          throw Error(Code::InputError, path + ": agent " + std::to_string(h.agents[i].id) +
                                            ": time goes back from t=" + std::to_string(p.back().t) + " to t=" +
                                            std::to_string(w.t));
        p.push_back(w);
      }
    }
  for (std::size_t i = 0; i < h.agents.size(); ++i) {
    const auto& p = plan.trajectories[i].waypoints;
    if (!p.empty() && !(std::abs(p.back().x) < 1e9 && std::abs(p.back().y) < 1e9))
      throw Error(Code::InputError, path + ": agent " + std::to_string(h.agents[i].id) + " ends at no point");
    plan.goals.push_back(p.empty() ? h.starts[i] : nearest_cell(p.back()));
  }
  io_detail::read_compact_stats(reader.stats_json(), path, plan);
  return plan;
}

void compact_plan_to_json(const std::string& compact_path, const std::string& json_path,
                          std::size_t memory_bytes) {
  // Pass 0: waypoints per agent, to cut the agents into groups that fit.
  std::vector<std::size_t> count;
  std::string stats;
  CompactPlanHeader header;
  {
    CompactPlanReader reader(compact_path);
    header = reader.header();
    count.assign(header.agents.size(), 0);
    double t0;
    std::vector<Trajectory> window;
    while (reader.next_window(t0, window))
      for (std::size_t i = 0; i < window.size(); ++i) count[i] += window[i].waypoints.size();
    stats = reader.stats_json();
  }
  AtomicWrite out(json_path);
  auto write = [&](const std::string& s) { out.write(s); };
  std::string text = "{\"format\":\"taut-plan\",\"version\":1,\"map\":";
  text += nlohmann::json(header.map).dump();
  if (!header.map_hash.empty()) text += ",\"map_hash\":" + nlohmann::json(header.map_hash).dump();
  text += ",\"width\":" + std::to_string(header.width) + ",\"height\":" + std::to_string(header.height) +
          ",\n\"agents\":[\n";
  write(text);
  const std::size_t budget = std::max<std::size_t>(1, memory_bytes / sizeof(Waypoint));
  std::size_t first = 0;
  while (first < header.agents.size()) {
    std::size_t last = first, held = 0;
    while (last < header.agents.size() && (last == first || held + count[last] <= budget)) held += count[last++];
    std::vector<std::vector<Waypoint>> paths(last - first);
    CompactPlanReader reader(compact_path);
    double t0;
    std::vector<Trajectory> window;
    while (reader.next_window(t0, window))
      for (std::size_t i = first; i < last; ++i) {
        auto& p = paths[i - first];
        for (const Waypoint& w : window[i].waypoints) {
          if (!p.empty() && p.back().t == w.t && p.back().x == w.x && p.back().y == w.y) continue;
          p.push_back(w);
        }
      }
    for (std::size_t i = first; i < last; ++i) {
      const auto& p = paths[i - first];
      text.clear();
      text += "{\"id\":" + std::to_string(header.agents[i].id) + ",\"radius\":";
      append_number(text, header.agents[i].radius);
      text += ",\"start\":[" + std::to_string(header.starts[i].x) + "," + std::to_string(header.starts[i].y) + "]";
      const Waypoint end = p.empty() ? Waypoint{0.0, double(header.starts[i].x), double(header.starts[i].y)} : p.back();
      const Cell goal = nearest_cell(end);
      text += ",\"goal\":[" + std::to_string(goal.x) + "," + std::to_string(goal.y) + "],\"path\":[";
      for (std::size_t k = 0; k < p.size(); ++k) {
        text += k ? ",[" : "[";
        append_number(text, p[k].t);
        text += ",";
        append_number(text, p[k].x);
        text += ",";
        append_number(text, p[k].y);
        text += "]";
      }
      text += i + 1 < header.agents.size() ? "]},\n" : "]}\n";
      write(text);
    }
    first = last;
  }
  write("],\n\"stats\":" + (stats.empty() ? std::string("{}") : stats) + "}\n");
  out.commit();
}

}  // namespace taut
