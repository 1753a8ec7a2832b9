#include "keep_invalid.hpp"

#include <nlohmann/json.hpp>

#include "taut/core/status.hpp"

namespace taut::cli {

namespace {

using Json = nlohmann::ordered_json;

Json validation_json(const PlanFile& plan, const ValidationReport& v) {
  auto id = [&](int index) { return plan.agents.at(static_cast<std::size_t>(index)).id; };
  Json pairs = Json::array();
  for (const PairConflict& c : v.conflicts)
    pairs.push_back({{"agents", {id(c.a), id(c.b)}},
                     {"first_contact", c.first_contact},
                     {"depth", -c.min_clearance},
                     {"deepest_at", c.min_time}});
  Json obstacles = Json::array();
  for (const ObstacleViolation& h : v.obstacles)
    obstacles.push_back({{"agent", id(h.agent)},
                         {"time", h.time},
                         {"depth", -h.clearance},
                         {"cell", h.cell.x >= 0 ? Json{h.cell.x, h.cell.y} : Json(nullptr)}});
  Json malformed = Json::array();
  for (int a : v.malformed) malformed.push_back(id(a));
  Json j;
  j["conflicts"] = v.conflicts.size();
  j["obstacle_hits"] = v.obstacles.size();
  j["malformed"] = v.malformed.size();
  j["pairs"] = std::move(pairs);
  j["obstacles"] = std::move(obstacles);
  j["malformed_agents"] = std::move(malformed);
  return j;
}

}  // namespace

std::string invalid_plan_json(const PlanFile& plan, const ValidationReport& report) {
  std::string text = plan_to_json(plan);
  // plan_to_json ends with the stats object and "\n}\n": add one member.
  const std::size_t close = text.rfind('}');
  if (close == std::string::npos) throw Error(Code::InternalError, "plan JSON without a closing brace");
  text.resize(close);
  while (!text.empty() && (text.back() == '\n' || text.back() == ' ')) text.pop_back();
  text += ",\n  \"validation\": " + validation_json(plan, report).dump() + "\n}\n";
  return text;
}

void write_invalid_plan(const PlanFile& plan, const ValidationReport& report, const std::string& path) {
  if (plan.solved) throw Error(Code::InternalError, "write_invalid_plan: the plan is marked solved");
  write_file_atomically(path, invalid_plan_json(plan, report));
}

}  // namespace taut::cli
