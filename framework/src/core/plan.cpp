#include "taut/core/plan.hpp"

namespace taut {

std::vector<CellId> DiscretePlan::path(std::size_t agent) const {
  std::vector<CellId> out;
  out.reserve(configs.size());
  for (const auto& c : configs) out.push_back(c[agent]);
  return out;
}

std::vector<Trajectory> to_trajectories(const Grid& grid, const DiscretePlan& plan,
                                        double start_time) {
  const std::size_t n = plan.agents();
  std::vector<Trajectory> out(n);
  for (std::size_t i = 0; i < n; ++i) {
    auto& w = out[i].waypoints;
    // Last step at which the agent moves; it stays put after that.
    int last = 0;
    for (int k = 1; k <= plan.steps(); ++k)
      if (plan.configs[k][i] != plan.configs[k - 1][i]) last = k;
    for (int k = 0; k <= last; ++k) {
      const CellId c = plan.configs[k][i];
      const Waypoint p{start_time + k, static_cast<double>(grid.x_of(c)),
                       static_cast<double>(grid.y_of(c))};
      // Drop the middle of a wait: keep the first and last waypoint of a run
      // of equal positions.
      if (w.size() >= 2 && w[w.size() - 1].x == p.x && w[w.size() - 1].y == p.y &&
          w[w.size() - 2].x == p.x && w[w.size() - 2].y == p.y) {
        w.back().t = p.t;
      } else {
        w.push_back(p);
      }
    }
  }
  return out;
}

}  // namespace taut
