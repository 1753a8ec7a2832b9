#include "to_plan_file.hpp"

namespace taut::cli {

PlanFile to_plan_file(const Grid& grid, const std::string& map, const Query& q, const PipelineResult& r) {
  PlanFile f;
  f.map = map.empty() ? grid.name : map;
  f.width = grid.width();
  f.height = grid.height();
  f.map_hash = map_hash(grid);
  f.agents = q.agents;
  for (std::size_t i = 0; i < q.size(); ++i) {
    f.starts.push_back(grid.cell(q.starts[i]));
    f.goals.push_back(grid.cell(q.goals[i]));
  }
  f.trajectories = r.trajectories;
  f.solved = r.solved;
  f.stats = r.stats;
  for (const StageTiming& t : r.timings) f.timings_ms[t.stage] += t.ms;
  f.timings_ms["total"] = r.total_ms;
  return f;
}

}  // namespace taut::cli
