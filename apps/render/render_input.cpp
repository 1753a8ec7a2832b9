// Loading a plan for drawing (see render_input.hpp).
#include "render/render_input.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <unordered_map>

#include "render/mapf_vis_file.hpp"
#include "taut/core/status.hpp"
#include "taut/core/validator.hpp"
#include "taut/io/compact_plan.hpp"
#include "taut/io/input_file.hpp"

namespace taut::render {

namespace {

using Json = nlohmann::json;

std::string slurp(const std::string& path) { return read_input_file(path); }

double number_or(const Json& o, std::initializer_list<const char*> keys, double fallback) {
  for (const char* k : keys)
    if (auto it = o.find(k); it != o.end() && it->is_number()) return it->get<double>();
  return fallback;
}

// Appends the entries of one list; `where` names it in messages.
void read_list(const Json& list, const std::string& where, const std::unordered_map<int, int>& index_of,
               std::vector<ConflictMark>& out) {
  if (!list.is_array()) throw Error(Code::InputError, where + ": expected an array");
  for (std::size_t k = 0; k < list.size(); ++k) {
    const Json& e = list[k];
    const std::string at = where + "[" + std::to_string(k) + "]";
    std::vector<int> ids;
    if (!e.is_object()) throw Error(Code::InputError, at + ": expected an object");
    if (auto it = e.find("agents"); it != e.end() && it->is_array()) {
      for (const Json& id : *it)
        if (id.is_number_integer()) ids.push_back(id.get<int>());
    } else if (auto one = e.find("agent"); one != e.end() && one->is_number_integer()) {
      ids.push_back(one->get<int>());
    }
    if (ids.empty() || ids.size() > 2) throw Error(Code::InputError, at + ": expected \"agents\": [id, id]");
    ConflictMark m;
    for (std::size_t j = 0; j < ids.size(); ++j) {
      auto found = index_of.find(ids[j]);
      if (found == index_of.end())
        throw Error(Code::InputError, at + ": no agent with id " + std::to_string(ids[j]));
      (j == 0 ? m.a : m.b) = found->second;
    }
    m.time = number_or(e, {"first_contact", "time", "t"}, 0.0);
    m.deepest = number_or(e, {"min_time", "deepest_time"}, m.time);
    m.depth = std::abs(number_or(e, {"depth", "min_clearance", "clearance"}, 0.0));
    out.push_back(m);
  }
}

}  // namespace

std::optional<std::vector<ConflictMark>> conflicts_listed_in(const std::string& plan_path,
                                                             const PlanFile& plan) {
  const std::string text = slurp(plan_path);
  if (text.find("\"conflicts\"") == std::string::npos) return std::nullopt;
  // Keep everything but the agents (already read by the plan reader).
  const auto skip_agents = [](int depth, Json::parse_event_t event, Json& parsed) {
    return !(event == Json::parse_event_t::key && depth == 1 && parsed == "agents");
  };
  const Json j = Json::parse(text, skip_agents, /*allow_exceptions=*/false);
  if (!j.is_object()) return std::nullopt;
  std::unordered_map<int, int> index_of;
  for (std::size_t i = 0; i < plan.agents.size(); ++i) index_of[plan.agents[i].id] = static_cast<int>(i);
  std::vector<ConflictMark> out;
  bool found = false;
  for (const Json* scope : {&j, j.contains("stats") ? &j["stats"] : nullptr}) {
    if (scope == nullptr || !scope->is_object()) continue;
    const std::string prefix = scope == &j ? plan_path + ": " : plan_path + ": stats.";
    for (const char* key : {"conflicts", "obstacle_hits", "obstacles"}) {
      auto it = scope->find(key);
      if (it == scope->end()) continue;
      found = true;
      read_list(*it, prefix + key, index_of, out);
    }
  }
  if (!found) return std::nullopt;
  std::sort(out.begin(), out.end(), [](const ConflictMark& x, const ConflictMark& y) { return x.time < y.time; });
  return out;
}

std::vector<ConflictMark> validate_conflicts(const Grid& grid, const PlanFile& plan) {
  std::vector<double> radii;
  radii.reserve(plan.agents.size());
  for (const Agent& a : plan.agents) radii.push_back(a.radius);
  const ValidationReport v = validate(grid, plan.trajectories, radii);
  std::vector<ConflictMark> out;
  for (const PairConflict& c : v.conflicts)
    out.push_back({c.a, c.b, c.first_contact, c.min_time, -c.min_clearance});
  for (const ObstacleViolation& h : v.obstacles) out.push_back({h.agent, -1, h.time, h.time, -h.clearance});
  std::sort(out.begin(), out.end(), [](const ConflictMark& x, const ConflictMark& y) { return x.time < y.time; });
  return out;
}

namespace {

std::vector<std::vector<Cell>> read_raw(const std::string& path, const RenderInput& in) {
  std::vector<std::vector<Cell>> raw;
  const bool json = path.size() >= 5 && path.compare(path.size() - 5, 5, ".json") == 0;
  if (json) {
    const PlanFile p = read_plan_file(path);
    for (const Trajectory& t : p.trajectories) {
      std::vector<Cell> cells;
      for (const Waypoint& w : t.waypoints)
        cells.push_back({static_cast<int>(std::lround(w.x)), static_cast<int>(std::lround(w.y))});
      raw.push_back(std::move(cells));
    }
  } else {
    raw = read_mapf_vis_file(path);
  }
  if (raw.size() != in.plan.agents.size())
    throw Error(Code::InputError, path + ": raw plan has " + std::to_string(raw.size()) + " agents, " +
                                      "the plan has " + std::to_string(in.plan.agents.size()));
  for (std::size_t i = 0; i < raw.size(); ++i)
    for (const Cell& c : raw[i])
      if (!in.grid.in_bounds(c.x, c.y))
        throw Error(Code::InputError, path + ": agent " + std::to_string(i) + " at (" + std::to_string(c.x) +
                                          ", " + std::to_string(c.y) + ") is outside the map");
  return raw;
}

}  // namespace

TimeSpan time_span(const PlanFile& plan) {
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (const Trajectory& t : plan.trajectories)
    if (!t.empty()) lo = std::min(lo, t.start_time()), hi = std::max(hi, t.end_time());
  if (!std::isfinite(lo) || !std::isfinite(hi)) return {};
  return {lo, hi};
}

PlanFile read_plan_to_draw(const std::string& path) {
  return is_compact_plan(path) ? read_compact_plan(path) : read_plan_file(path);
}

RenderInput load_render_input(const RenderSources& sources, PlanFile plan, Grid grid,
                              const std::string& grid_name) {
  RenderInput in;
  check_plan_map(sources.plan, plan.width, plan.height, plan.map_hash, grid, grid_name);
  in.plan = std::move(plan);
  in.grid = std::move(grid);
  if (!sources.raw.empty()) in.raw = read_raw(sources.raw, in);
  if (is_compact_plan(sources.plan)) {
    in.conflicts = validate_conflicts(in.grid, in.plan);
  } else if (auto listed = conflicts_listed_in(sources.plan, in.plan)) {
    in.conflicts = std::move(*listed);
    in.conflicts_from_plan = true;
  } else {
    in.conflicts = validate_conflicts(in.grid, in.plan);
  }
  return in;
}

}  // namespace taut::render
