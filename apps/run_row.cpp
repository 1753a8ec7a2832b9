#include "run_row.hpp"

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

namespace taut::cli {

namespace {

using Json = nlohmann::json;

std::string num(double v) {
  if (!std::isfinite(v)) return "";
  std::ostringstream os;
  os.precision(10);
  os << v;
  return os.str();
}

// The plan file's "stats" (and "validation") without its agents. taut's
// writer puts them last, so only the tail is parsed; any other layout gets a
// full parse that skips the agents.
Json read_plan_summary(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return nullptr;
  std::ostringstream ss;
  ss << in.rdbuf();
  const std::string text = ss.str();
  try {
    const std::size_t at = text.rfind("\n  \"stats\": ");
    if (at != std::string::npos) {
      Json tail = Json::parse("{" + text.substr(at + 1), nullptr, false);
      if (tail.is_object()) return tail;
    }
    const auto skip_agents = [](int depth, Json::parse_event_t event, Json& parsed) {
      return !(depth == 1 && event == Json::parse_event_t::key && parsed == "agents");
    };
    return Json::parse(text, skip_agents);
  } catch (const Json::exception&) {
    return nullptr;
  }
}

std::string fixed3(double v) {  // milliseconds and megabytes
  if (!std::isfinite(v)) return "";
  std::ostringstream os;
  os.setf(std::ios::fixed);
  os.precision(3);
  os << v;
  return os.str();
}

std::string last_line(const std::string& path) {
  std::ifstream in(path);
  std::string line, last;
  while (std::getline(in, line))
    if (!line.empty()) last = line.rfind("taut: ", 0) == 0 ? line.substr(6) : line;
  if (last.size() > 300) last = last.substr(0, 300) + "...";
  return last;
}

double stat(const Json& stats, const char* key) {
  auto it = stats.find(key);
  return it != stats.end() && it->is_number() ? it->get<double>() : std::nan("");
}

void fill_stats(ResultRow& row, const Json& plan) {
  const Json& stats = plan.contains("stats") ? plan["stats"] : Json::object();
  auto& v = row.values;
  if (stats.contains("solved") && stats["solved"].is_boolean()) v["solved"] = stats["solved"].get<bool>() ? "1" : "0";
  for (const char* k : {"makespan", "sum_of_costs", "length", "raw_length", "lower_bound",
                        "intersections_introduced", "conflicts_found"})
    v[k] = num(stat(stats, k));
  const double length = stat(stats, "length"), raw = stat(stats, "raw_length"), lb = stat(stats, "lower_bound");
  // Of the final plan (the smoother's own figures are before any repair).
  if (raw > 0.0) v["reduction"] = num((raw - length) / raw);
  if (lb > 0.0) v["length_over_lower_bound"] = num(length / lb);
  double remaining = stat(stats, "conflicts_remaining");
  if (plan.contains("validation") && plan["validation"].contains("conflicts"))
    remaining = plan["validation"]["conflicts"].get<double>();
  else if (std::isnan(remaining) && v["solved"] == "1")
    remaining = 0.0;
  v["conflicts_remaining"] = num(remaining);
  if (stats.contains("timings_ms") && stats["timings_ms"].is_object()) {
    std::string stages;
    double solve = 0.0;
    for (const auto& [stage, value] : stats["timings_ms"].items()) {
      if (!value.is_number()) continue;
      if (stage == "total") {
        v["total_ms"] = fixed3(value.get<double>());
        continue;
      }
      stages += (stages.empty() ? "" : ";") + stage + "=" + fixed3(value.get<double>());
      if (stage != "validate") solve += value.get<double>();
    }
    v["stage_ms"] = stages;
    v["solve_ms"] = fixed3(solve);
  }
}

}  // namespace

std::string status_word(const ChildExit& e) {
  if (e.over_memory) return "out_of_memory";
  if (e.timed_out) return "timeout";
  if (e.signal) return "crashed";
  switch (e.exit_code) {
    case 0: return "solved";
    case 10: return "no_solution";
    case 11: return "invalid";
    case 20: return "time_limit";
    case 21: return "cancelled";
    case 22: return "out_of_memory";
    default: return "error";
  }
}

ResultRow make_row(const Run& run, const ChildExit& e, const std::string& plan_path, const std::string& log_path) {
  ResultRow row;
  auto& v = row.values;
  v["map"] = run.key.map;
  v["scenario"] = run.key.scenario;
  v["agents"] = std::to_string(run.key.agents);
  v["config"] = run.key.config;
  v["seed"] = std::to_string(run.key.seed);
  v["status"] = status_word(e);
  const bool killed = e.timed_out || e.over_memory;
  v["exit_code"] = e.signal || killed ? "" : std::to_string(e.exit_code);
  v["solved"] = "0";
  v["wall_ms"] = fixed3(e.wall_ms);
  v["peak_rss_mb"] = fixed3(e.peak_rss_mb);
  if (std::filesystem::exists(plan_path))
    if (const Json plan = read_plan_summary(plan_path); plan.is_object()) fill_stats(row, plan);
  if (e.exit_code != 0 || e.signal || killed) v["solved"] = "0";
  if (e.over_memory)
    v["message"] = "killed at " + num(std::round(e.peak_rss_mb)) + " MB resident, over the run's memory (--mem)";
  else if (e.timed_out)
    v["message"] = "killed after " + num(std::round(e.wall_ms) / 1000.0) + " s (sweep time-out)";
  else if (e.signal)
    v["message"] = "ended by signal " + std::to_string(e.signal) + " (" + strsignal(e.signal) + ")" +
                   (last_line(log_path).empty() ? "" : ": " + last_line(log_path));
  else if (e.exit_code != 0)
    v["message"] = last_line(log_path);
  return row;
}

}  // namespace taut::cli
