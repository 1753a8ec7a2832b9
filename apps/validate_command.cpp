// taut validate: check a plan file with the exact continuous-time validator.
// The grid comes from --map (a MovingAI .map or a ROS map_server .yaml),
// from a pipeline's graph stage (--config, e.g. an OctoMap slice), the same
// way `taut plan` built it, or from the map the plan records; it must be the
// plan's map (size and hash).
#include <cmath>
#include <iostream>
#include <sstream>

#include "commands.hpp"
#include "validate_compact.hpp"
#include "taut/io/compact_plan.hpp"
#include "plan_map.hpp"
#include "taut/core/status.hpp"
#include "taut/core/validator.hpp"
#include "taut/io/plan_file.hpp"
#include "validate_floor.hpp"

namespace taut::cli {

namespace {

struct ValidateOptions {
  std::string plan;
  PlanMapOptions grid;
  int show = 10;
  std::string events;         // --events FILE: the floor as it changed during the run
  double leave_within = 30.0;
};

int check_run(const ValidateOptions& o);

// The exact check, then (with --events) the check against the changing floor.
int run_validate(const ValidateOptions& o) {
  if (!(o.leave_within >= 0.0) || !std::isfinite(o.leave_within))
    return report_error(static_cast<int>(Code::UsageError), "validate: --leave-within must be a number >= 0");
  if (o.events.empty() && o.leave_within != 30.0)
    return report_error(static_cast<int>(Code::UsageError), "validate: --leave-within goes with --events FILE");
  const int code = check_run(o);
  if (code != 0 || o.events.empty()) return code;
  std::string recorded;
  if (is_compact_plan(o.plan)) recorded = CompactPlanReader(o.plan).header().map;
  else recorded = read_plan_file(o.plan).map;
  const PlanGrid g = load_plan_grid("validate", o.plan, recorded, o.grid);
  return validate_floor(o.plan, g.grid, o.events, o.leave_within, o.show);
}

int check_run(const ValidateOptions& o) {
  if (o.show < 0)
    return report_error(static_cast<int>(Code::UsageError),
                        "validate: --show " + std::to_string(o.show) + ": must be 0 or more");
  if (is_compact_plan(o.plan)) {
    const std::string recorded = CompactPlanReader(o.plan).header().map;
    const PlanGrid g = load_plan_grid("validate", o.plan, recorded, o.grid);
    return validate_compact_command(o.plan, g.grid, g.name, o.show);
  }
  const PlanFile plan = read_plan_file(o.plan);
  const PlanGrid g = load_plan_grid("validate", o.plan, plan.map, o.grid);
  const Grid& grid = g.grid;
  check_plan_map(o.plan, plan.width, plan.height, plan.map_hash, grid, g.name);
  std::vector<double> radii;
  for (const Agent& a : plan.agents) radii.push_back(a.radius);
  const ValidationReport v = validate(grid, plan.trajectories, radii);
  if (v.ok()) {
    std::cout << "ok: " << plan.agents.size() << " agents, no collision, no obstacle hit\n";
    return 0;
  }
  std::ostringstream line;
  line << "invalid: " << v.conflicts.size() << " colliding pair(s), " << v.obstacles.size()
       << " obstacle hit(s), " << v.malformed.size() << " malformed trajectory(ies)";
  std::cout << line.str() << '\n';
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
  return report_error(static_cast<int>(Code::InvalidPlan), o.plan + ": " + line.str());
}

}  // namespace

void add_validate_command(CLI::App& app, int& exit_code) {
  auto o = std::make_shared<ValidateOptions>();
  CLI::App* cmd = app.add_subcommand(
      "validate", "Check a plan file: exit 0 iff collision-free in continuous time and inside the map");
  cmd->add_option("plan", o->plan, "plan file: taut plan JSON, or taut run output (.json or compact .tpc)")
      ->required();
  add_plan_map_options(cmd, o->grid);
  cmd->add_option("--show", o->show, "how many problems to list (default 10)");
  cmd->add_option("--events", o->events,
                  "a run's events file (taut run --events): also check that no agent enters a closed cell, "
                  "one caught in a closing cell gets out, and a broken-down agent stays put");
  cmd->add_option("--leave-within", o->leave_within,
                  "with --events: steps an agent caught in a closing cell has to get out (default 30)");
  cmd->callback([o, &exit_code] { exit_code = run_validate(*o); });
}

}  // namespace taut::cli
