// The taut plan file (JSON, see plan_file.hpp).
//
// Numbers are written in the shortest form that reads back to the same
// double. JSON has no NaN or infinity: such a number is written as null; a
// null stats entry reads back as NaN. One agent per line keeps large plans
// readable and diffable.
#include "taut/io/plan_file.hpp"

#include <charconv>
#include <cstdio>
#include <cmath>
#include <limits>
#include <nlohmann/json.hpp>
#include <set>

#include "json_reader.hpp"
#include "json_scan.hpp"
#include "taut/core/status.hpp"
#include "text_file.hpp"

namespace taut {

namespace {

using Json = nlohmann::json;
using OrderedJson = nlohmann::ordered_json;
using io_detail::quote;
using io_detail::Reader;

constexpr const char* kFormat = "taut-plan";
// Version 2: a stat of a plugin type that backs two or more instances of the
// pipeline is written as "<instance id>.<key>". Version 3: paths in metres
// ("frame": {"units": "m"}), written only then, so that older readers refuse
// such a file rather than read metres as cells. Versions 1 and 2 read as before.
constexpr int kVersion = 3;
constexpr int kCellsVersion = 2;
constexpr int kOldestVersion = 1;
constexpr std::size_t kMaxDepth = 32;     // a plan file nests 5 levels

// ---- writing ----------------------------------------------------------------

std::string dump(const OrderedJson& j, int indent = -1) {
  return j.dump(indent, ' ', false, OrderedJson::error_handler_t::replace);
}

template <typename T>
void append_number(std::string& out, T v) {
  if constexpr (std::is_floating_point_v<T>) {
    if (!std::isfinite(v)) {
      out += "null";
      return;
    }
  }
  char buf[32];
  const auto res = std::to_chars(buf, buf + sizeof buf, v);  // shortest round-trip form
  out.append(buf, res.ptr);
}

void append_cell(std::string& out, Cell c) {
  out += '[';
  append_number(out, c.x);
  out += ',';
  append_number(out, c.y);
  out += ']';
}

// Plan coordinates to the map frame's metres and back.
double metres_x(const PlanFile& p, double x) { return p.frame.origin_x + (x + 0.5) * p.frame.resolution; }
double metres_y(const PlanFile& p, double y) { return p.frame.origin_y + (p.height - 0.5 - y) * p.frame.resolution; }

double snap(double v) {
  const double r = std::round(v);
  return std::abs(v - r) < 1e-9 ? r : v;
}

void paths_from_metres(PlanFile& p) {
  for (Trajectory& t : p.trajectories)
    for (Waypoint& w : t.waypoints) {
      w.x = snap((w.x - p.frame.origin_x) / p.frame.resolution - 0.5);
      w.y = snap(p.height - 0.5 - (w.y - p.frame.origin_y) / p.frame.resolution);
    }
}

void append_agent(std::string& out, const PlanFile& plan, std::size_t i) {
  out += "{\"id\":";
  append_number(out, plan.agents[i].id);
  out += ",\"radius\":";
  append_number(out, plan.agents[i].radius);
  out += ",\"start\":";
  append_cell(out, plan.starts[i]);
  out += ",\"goal\":";
  append_cell(out, plan.goals[i]);
  out += ",\"path\":[";
  if (i < plan.trajectories.size()) {
    const auto& w = plan.trajectories[i].waypoints;
    for (std::size_t k = 0; k < w.size(); ++k) {
      out += k ? ",[" : "[";
      append_number(out, w[k].t);
      out += ',';
      append_number(out, plan.frame.metres ? metres_x(plan, w[k].x) : w[k].x);
      out += ',';
      append_number(out, plan.frame.metres ? metres_y(plan, w[k].y) : w[k].y);
      out += ']';
    }
  }
  out += "]}";
}

OrderedJson stats_json(const PlanFile& plan) {
  OrderedJson s;
  s["solved"] = plan.solved;
  for (const auto& [key, value] : plan.stats) {
    if (key == "solved" || key == "timings_ms")
      throw Error(Code::InternalError, "plan stats: '" + key + "' is a reserved name");
    s[key] = value;
  }
  OrderedJson t = OrderedJson::object();
  for (const auto& [key, value] : plan.timings_ms) t[key] = value;
  s["timings_ms"] = std::move(t);
  return s;
}

// ---- reading ----------------------------------------------------------------


std::string agent_where(std::size_t i) { return "agents[" + std::to_string(i) + "]"; }

Trajectory read_path(const Reader& r, const Json& path, const std::string& where) {
  Trajectory traj;
  traj.waypoints.reserve(path.size());
  for (std::size_t k = 0; k < path.size(); ++k) {
    const Json& p = path[k];
    const std::string at = where + "[" + std::to_string(k) + "]";
    if (!p.is_array() || p.size() != 3 || !p[0].is_number() || !p[1].is_number() || !p[2].is_number())
      r.fail(at, "expected [t, x, y], got " + quote(p));
    const Waypoint w{p[0].get<double>(), p[1].get<double>(), p[2].get<double>()};
    if (!traj.waypoints.empty() && !(w.t > traj.waypoints.back().t))
      r.fail(at, "t " + quote(p[0]) + " does not increase (previous t " + quote(path[k - 1][0]) + ")");
    traj.waypoints.push_back(w);
  }
  return traj;
}

// Parses the file. Each agent's "path" becomes a Trajectory in `paths` as
// soon as it is read and a binary marker in the tree (JSON text cannot hold
// one), so a large plan never sits in memory as a tree of numbers.
Json parse(const std::string& text, const std::string& file, const Reader& r,
           std::vector<Trajectory>& paths) {
  using Event = Json::parse_event_t;
  std::string top_key, agent_key;
  bool in_agents = false;
  std::size_t agent = 0;  // index of the next element of "agents"
  const auto on_event = [&](int depth, Event event, Json& parsed) {
    if (event == Event::key && depth == 1) {
      top_key = parsed.get<std::string>();
      in_agents = false;
    } else if (event == Event::array_start && depth == 1) {
      in_agents = top_key == "agents";
      agent = 0;
    } else if (in_agents && depth == 2 &&
               (event == Event::object_start || event == Event::array_start || event == Event::value)) {
      ++agent;
      agent_key.clear();
    } else if (in_agents && event == Event::key && depth == 3) {
      agent_key = parsed.get<std::string>();
    } else if (in_agents && event == Event::array_end && depth == 3 && agent_key == "path") {
      if (paths.size() < agent) paths.resize(agent);
      paths[agent - 1] = read_path(r, parsed, agent_where(agent - 1) + ".path");
      parsed = Json::binary({});
    }
    return true;
  };
  try {
    return Json::parse(text, on_event);
  } catch (const Json::parse_error& e) {
    throw Error(Code::InputError, file + ":" + io_detail::json_syntax_error(text, e.byte, e.what()));
  }
}

void read_agent(const Reader& r, const Json& a, std::size_t i, std::vector<Trajectory>& paths,
                PlanFile& plan) {
  const std::string where = agent_where(i);
  if (!a.is_object()) r.fail(where, "expected an object");
  Agent agent;
  agent.id = r.integer(r.member(a, "id", where), where + ".id");
  if (!r.member(a, "radius", where).is_number()) r.fail(where + ".radius", "expected a number");
  agent.radius = r.number(a["radius"], where + ".radius");
  if (!(agent.radius > 0.0 && agent.radius < 0.5))
    r.fail(where + ".radius", std::to_string(agent.radius) + " is outside (0, 0.5)");
  plan.starts.push_back(r.cell(r.member(a, "start", where), where + ".start", plan.width, plan.height));
  plan.goals.push_back(r.cell(r.member(a, "goal", where), where + ".goal", plan.width, plan.height));
  if (!r.member(a, "path", where).is_binary()) r.fail(where + ".path", "expected an array of [t, x, y]");
  plan.agents.push_back(agent);
  plan.trajectories.push_back(std::move(paths[i]));
}


void read_frame(const Reader& r, const Json& f, PlanFrame& frame) {
  if (!f.is_object()) r.fail("frame", "expected an object");
  frame.recorded = true;
  frame.resolution = r.number(r.member(f, "resolution", "frame"), "frame.resolution");
  if (!(frame.resolution > 0.0 && std::isfinite(frame.resolution)))
    r.fail("frame.resolution", "must be a positive number (metres per cell)");
  const Json& o = r.member(f, "origin", "frame");
  if (!o.is_array() || o.size() != 2 || !o[0].is_number() || !o[1].is_number())
    r.fail("frame.origin", "expected [x, y], got " + quote(o));
  frame.origin_x = r.number(o[0], "frame.origin[0]");
  frame.origin_y = r.number(o[1], "frame.origin[1]");
  if (!std::isfinite(frame.origin_x) || !std::isfinite(frame.origin_y)) r.fail("frame.origin", "expected finite numbers");
  const Json& u = r.member(f, "units", "frame");
  if (u != "cells" && u != "m") r.fail("frame.units", "expected \"cells\" or \"m\", got " + quote(u));
  frame.metres = u == "m";
}

}  // namespace

namespace io_detail {

void read_plan_stats(const Reader& r, const Json& stats, PlanFile& plan) {
  if (!stats.is_object()) r.fail("stats", "expected an object");
  for (const auto& [key, value] : stats.items()) {
    const std::string where = "stats." + key;
    if (key == "solved") {
      if (!value.is_boolean()) r.fail(where, "expected true or false, got " + quote(value));
      plan.solved = value.get<bool>();
    } else if (key == "timings_ms") {
      if (!value.is_object()) r.fail(where, "expected an object");
      for (const auto& [stage, ms] : value.items()) plan.timings_ms[stage] = r.number(ms, where + "." + stage);
    } else if (value.is_number() || value.is_null()) {
      plan.stats[key] = r.number(value, where);
    }
    // Entries of other types come from later versions; they are skipped.
  }
}

}  // namespace io_detail

std::string map_hash(const Grid& grid) {
  std::uint64_t h = 0xcbf29ce484222325ULL;  // FNV-1a 64 offset basis
  for (int y = 0; y < grid.height(); ++y)
    for (int x = 0; x < grid.width(); ++x) {
      h ^= grid.blocked(x, y) ? 1u : 0u;
      h *= 0x100000001b3ULL;  // FNV-1a 64 prime
    }
  char buf[8 + 16 + 1];
  std::snprintf(buf, sizeof buf, "fnv1a64:%016llx", static_cast<unsigned long long>(h));
  return buf;
}

void check_plan_map(const std::string& plan_path, int width, int height, const std::string& hash,
                    const Grid& grid, const std::string& grid_name) {
  if (width != grid.width() || height != grid.height())
    throw Error(Code::InputError, plan_path + ": plan is for a " + std::to_string(width) + "x" +
                                      std::to_string(height) + " map, " + grid_name + " is " +
                                      std::to_string(grid.width()) + "x" + std::to_string(grid.height()));
  if (hash.empty()) return;  // older plan files record no hash
  const std::string here = map_hash(grid);
  if (hash != here)
    throw Error(Code::InputError, plan_path + ": map " + grid_name +
                                      " differs from the one the plan was made on (hash " + hash +
                                      " recorded, " + here + " here)");
}

std::string plan_to_json(const PlanFile& plan) {
  const std::size_t n = plan.agents.size();
  if (plan.starts.size() != n || plan.goals.size() != n ||
      (!plan.trajectories.empty() && plan.trajectories.size() != n))
    throw Error(Code::InternalError, "plan has " + std::to_string(n) + " agents but " +
                                         std::to_string(plan.starts.size()) + " starts, " +
                                         std::to_string(plan.goals.size()) + " goals and " +
                                         std::to_string(plan.trajectories.size()) + " trajectories");
  std::string out = "{\n  \"format\": \"";
  out += kFormat;
  out += "\",\n  \"version\": " + std::to_string(plan.frame.metres ? kVersion : kCellsVersion);
  out += ",\n  \"map\": " + dump(OrderedJson(plan.map));
  out += ",\n  \"width\": " + std::to_string(plan.width);
  out += ",\n  \"height\": " + std::to_string(plan.height);
  if (!plan.map_hash.empty()) out += ",\n  \"map_hash\": " + dump(OrderedJson(plan.map_hash));
  if (plan.frame.recorded || plan.frame.metres) {
    out += ",\n  \"frame\": {\"resolution\": ";
    append_number(out, plan.frame.resolution);
    out += ", \"origin\": [";
    append_number(out, plan.frame.origin_x);
    out += ", ";
    append_number(out, plan.frame.origin_y);
    out += plan.frame.metres ? "], \"units\": \"m\"}" : "], \"units\": \"cells\"}";
  }
  out += ",\n  \"agents\": [";
  for (std::size_t i = 0; i < n; ++i) {
    out += i ? ",\n    " : "\n    ";
    append_agent(out, plan, i);
  }
  out += n ? "\n  ],\n  \"stats\": " : "],\n  \"stats\": ";
  std::string stats = dump(stats_json(plan), 2);
  for (std::size_t at = stats.find('\n'); at != std::string::npos; at = stats.find('\n', at + 3))
    stats.replace(at, 1, "\n  ");
  out += stats;
  out += "\n}\n";
  return out;
}

void write_plan_file(const PlanFile& plan, const std::string& path) {
  write_file_atomically(path, plan_to_json(plan));
}

PlanFile read_plan_file(const std::string& path) {
  const std::string text = io_detail::read_text_file(path);
  // Depth, overflowing numbers and duplicate keys first: nlohmann would
  // recurse without bound, throw without a position, or keep the last key.
  io_detail::check_json_text(text, path, kMaxDepth);
  const Reader r(path, text);
  std::vector<Trajectory> paths;
  const Json j = parse(text, path, r, paths);
  if (!j.is_object()) r.fail("", "expected a JSON object");
  const Json& format = r.member(j, "format", "");
  if (format != kFormat) r.fail("format", "not a taut plan file (format is " + quote(format) + ")");
  const Json& version = r.member(j, "version", "");
  if (!version.is_number_integer() || version < kOldestVersion || version > kVersion)
    r.fail("version", "unsupported version " + quote(version) + " (this build reads versions " +
                          std::to_string(kOldestVersion) + " to " + std::to_string(kVersion) + ")");
  PlanFile plan;
  if (auto it = j.find("map"); it != j.end()) {
    if (!it->is_string()) r.fail("map", "expected a string, got " + quote(*it));
    plan.map = it->get<std::string>();
  }
  if (auto it = j.find("map_hash"); it != j.end()) {
    if (!it->is_string()) r.fail("map_hash", "expected a string, got " + quote(*it));
    plan.map_hash = it->get<std::string>();
  }
  plan.width = r.integer(r.member(j, "width", ""), "width");
  plan.height = r.integer(r.member(j, "height", ""), "height");
  if (plan.width <= 0 || plan.height <= 0)
    r.fail("", "map size " + std::to_string(plan.width) + "x" + std::to_string(plan.height) +
                   " is not positive");
  const Json& agents = r.member(j, "agents", "");
  if (!agents.is_array()) r.fail("agents", "expected an array");
  paths.resize(agents.size());
  std::set<int> ids;
  for (std::size_t i = 0; i < agents.size(); ++i) {
    read_agent(r, agents[i], i, paths, plan);
    if (!ids.insert(plan.agents.back().id).second)
      r.fail(agent_where(i) + ".id", "id " + std::to_string(plan.agents.back().id) + " appears twice");
  }
  if (auto it = j.find("stats"); it != j.end()) io_detail::read_plan_stats(r, *it, plan);
  if (auto it = j.find("frame"); it != j.end()) read_frame(r, *it, plan.frame);
  if (plan.frame.metres && version.get<int>() < kVersion)
    r.fail("frame.units", "paths in metres need version " + std::to_string(kVersion));
  if (plan.frame.metres) paths_from_metres(plan);
  return plan;
}

}  // namespace taut
