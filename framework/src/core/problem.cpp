#include "taut/core/problem.hpp"

#include <algorithm>
#include <string>
#include <unordered_map>

#include "taut/core/status.hpp"

namespace taut {

double Query::max_radius() const {
  double r = 0.0;
  for (const auto& a : agents) r = std::max(r, a.radius);
  return r;
}

bool Query::any_held() const {
  return std::any_of(held.begin(), held.end(), [](std::uint8_t h) { return h != 0; });
}

namespace {
std::string cell_text(const Grid& g, CellId c) {
  return "(" + std::to_string(g.x_of(c)) + ", " + std::to_string(g.y_of(c)) + ")";
}
}  // namespace

void check_query(const Grid& grid, const Query& q) {
  if (q.starts.size() != q.agents.size() || q.goals.size() != q.agents.size())
    throw Error(Code::InputError, "query has " + std::to_string(q.agents.size()) + " agents but " +
                                      std::to_string(q.starts.size()) + " starts and " +
                                      std::to_string(q.goals.size()) + " goals");
  if (!q.held.empty() && q.held.size() != q.agents.size())
    throw Error(Code::InputError, "query has " + std::to_string(q.agents.size()) + " agents but " +
                                      std::to_string(q.held.size()) + " held flags");
  std::unordered_map<CellId, std::size_t> seen_start, seen_goal;
  for (std::size_t i = 0; i < q.agents.size(); ++i) {
    const std::string who = "agent " + std::to_string(q.agents[i].id);
    const double r = q.agents[i].radius;
    if (!(r > 0.0 && r < 0.5))
      throw Error(Code::InputError, who + ": radius " + std::to_string(r) + " outside (0, 0.5)");
    for (auto [cell, what, seen] : {std::tuple{q.starts[i], "start", &seen_start},
                                    std::tuple{q.goals[i], "goal", &seen_goal}}) {
      if (cell < 0 || cell >= static_cast<CellId>(grid.size()))
        throw Error(Code::InputError, who + ": " + what + " is outside the map");
      if (!grid.free(cell))
        throw Error(Code::InputError, who + ": " + what + " " + cell_text(grid, cell) +
                                          " is on an obstacle");
      if (seen == &seen_goal && q.horizon > 0) continue;  // windows: goals may repeat
      auto [it, fresh] = seen->emplace(cell, i);
      if (!fresh)
        throw Error(Code::InputError, who + ": " + what + " " + cell_text(grid, cell) +
                                          " is also agent " +
                                          std::to_string(q.agents[it->second].id) + "'s " + what);
    }
  }
}

}  // namespace taut
