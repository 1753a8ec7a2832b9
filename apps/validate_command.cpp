// taut validate: check a plan file with the exact continuous-time validator.
#include <iostream>

#include "commands.hpp"
#include "validate_compact.hpp"
#include "taut/io/compact_plan.hpp"
#include "taut/core/status.hpp"
#include "taut/core/validator.hpp"
#include "taut/io/movingai.hpp"
#include "taut/io/plan_file.hpp"

namespace taut::cli {

namespace {

struct ValidateOptions {
  std::string plan, map;
  int show = 10;
};

int run_validate(const ValidateOptions& o) {
  if (is_compact_plan(o.plan)) return validate_compact_command(o.plan, o.map, o.show);
  const PlanFile plan = read_plan_file(o.plan);
  const Grid grid = read_movingai_map(o.map);
  if (plan.width != grid.width() || plan.height != grid.height())
    return report_error(static_cast<int>(Code::InputError),
                        o.plan + ": plan is for a " + std::to_string(plan.width) + "x" +
                            std::to_string(plan.height) + " map, " + o.map + " is " +
                            std::to_string(grid.width()) + "x" + std::to_string(grid.height()));
  std::vector<double> radii;
  for (const Agent& a : plan.agents) radii.push_back(a.radius);
  const ValidationReport v = validate(grid, plan.trajectories, radii);
  if (v.ok()) {
    std::cout << "ok: " << plan.agents.size() << " agents, no collision, no obstacle hit\n";
    return 0;
  }
  std::cout << "invalid: " << v.conflicts.size() << " colliding pair(s), " << v.obstacles.size()
            << " obstacle hit(s), " << v.malformed.size() << " malformed trajectory(ies)\n";
  int shown = 0;
  for (const PairConflict& c : v.conflicts) {
    if (shown++ >= o.show) break;
    std::cout << "  collision: agents " << plan.agents[c.a].id << " and " << plan.agents[c.b].id
              << ", first contact t=" << c.first_contact << ", deepest overlap "
              << -c.min_clearance << " at t=" << c.min_time << '\n';
  }
  for (const ObstacleViolation& h : v.obstacles) {
    if (shown++ >= o.show) break;
    std::cout << "  obstacle: agent " << plan.agents[h.agent].id << " at t=" << h.time;
    if (h.cell.x >= 0) std::cout << " hits cell (" << h.cell.x << ", " << h.cell.y << ")";
    else std::cout << " leaves the map";
    std::cout << ", clearance " << h.clearance << '\n';
  }
  for (int a : v.malformed) {
    if (shown++ >= o.show) break;
    std::cout << "  malformed: agent " << plan.agents[a].id << " (empty or times not increasing)\n";
  }
  return static_cast<int>(Code::InvalidPlan);
}

}  // namespace

void add_validate_command(CLI::App& app, int& exit_code) {
  auto o = std::make_shared<ValidateOptions>();
  CLI::App* cmd = app.add_subcommand(
      "validate", "Check a plan file: exit 0 iff collision-free in continuous time and inside the map");
  cmd->add_option("plan", o->plan, "plan file (JSON) written by taut plan")->required();
  cmd->add_option("--map", o->map, "the MovingAI .map the plan is for")->required();
  cmd->add_option("--show", o->show, "how many problems to list (default 10)");
  cmd->callback([o, &exit_code] { exit_code = run_validate(*o); });
}

}  // namespace taut::cli
