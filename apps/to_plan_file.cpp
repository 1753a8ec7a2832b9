#include "to_plan_file.hpp"

namespace taut::cli {

PlanFrame plan_frame(const Grid& grid, bool metres) {
  PlanFrame f;
  f.resolution = grid.frame.resolution;
  f.origin_x = grid.frame.origin_x;
  f.origin_y = grid.frame.origin_y;
  f.recorded = metres || f.resolution != 1.0 || f.origin_x != 0.0 || f.origin_y != 0.0;
  f.metres = metres;
  return f;
}

PlanFile to_plan_file(const Grid& grid, const std::string& map, const Query& q, const PipelineResult& r,
                      bool metres) {
  PlanFile f;
  f.frame = plan_frame(grid, metres);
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
