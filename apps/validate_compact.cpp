#include "validate_compact.hpp"

#include <iostream>

#include "commands.hpp"
#include "taut/io/compact_plan.hpp"
#include "taut/core/status.hpp"

namespace taut::cli {

int validate_compact_command(const std::string& plan, Grid grid, const std::string& grid_name, int show) {
  grid.name = grid_name;  // validate_compact_plan names it when it is not the plan's map
  const CompactValidation v = validate_compact_plan(grid, plan);
  const std::size_t agents = CompactPlanReader(plan).header().agents.size();
  if (v.ok()) {
    std::cout << "ok: " << agents << " agents, " << v.windows
              << " windows, no collision, no obstacle hit\n";
    return 0;
  }
  std::cout << "invalid: " << v.report.conflicts.size() << " colliding pair(s), "
            << v.report.obstacles.size() << " obstacle hit(s), " << v.report.malformed.size()
            << " malformed trajectory(ies)" << (v.problem.empty() ? "" : "; " + v.problem) << '\n';
  int shown = 0;
  for (const PairConflict& c : v.report.conflicts)
    if (shown++ < show)
      std::cout << "  collision: agents " << c.a << " and " << c.b << ", first contact t=" << c.first_contact << '\n';
  for (const ObstacleViolation& h : v.report.obstacles)
    if (shown++ < show) std::cout << "  obstacle: agent " << h.agent << " at t=" << h.time << '\n';
  return static_cast<int>(Code::InvalidPlan);
}

}  // namespace taut::cli
