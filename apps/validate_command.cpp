// taut validate: check a plan file with the exact continuous-time validator.
// The grid comes from --map (a MovingAI file) or from a pipeline's graph
// stage (--config, e.g. an OctoMap slice), the same way `taut plan` built it.
#include <iostream>
#include <sstream>

#include "commands.hpp"
#include "validate_compact.hpp"
#include "taut/io/compact_plan.hpp"
#include "interrupt.hpp"
#include "plugin_path_option.hpp"
#include "taut/core/status.hpp"
#include "taut/core/validator.hpp"
#include "taut/io/map_file.hpp"
#include "taut/io/movingai.hpp"
#include "taut/io/plan_file.hpp"
#include "taut/runtime/pipeline.hpp"

namespace taut::cli {

namespace {

struct ValidateOptions {
  std::string plan, map, config, unknown = "blocked";
  std::vector<std::string> plugin_paths;
  int show = 10;
};

UnknownCells unknown_cells(const ValidateOptions& o) {
  return o.unknown == "free" ? UnknownCells::Free : UnknownCells::Blocked;
}

Grid load_grid(const ValidateOptions& o) {
  if (o.config.empty()) return read_map(o.map, unknown_cells(o));
  Registry registry;
  add_plugin_paths(registry, o.plugin_paths);
  Pipeline pipeline = Pipeline::from_file(o.config, registry);
  if (o.map.empty() && !pipeline.has_graph_stage())
    throw Error(Code::UsageError, "validate: --map is required (" + o.config + " has no graph stage)");
  return pipeline.build_graph({o.map}, pipeline.deadline(interrupt_flag()));
}

int run_validate(const ValidateOptions& o) {
  if (o.map.empty() && o.config.empty())
    return report_error(static_cast<int>(Code::UsageError),
                        "validate: give --map M.map or --config C.toml (the pipeline's graph stage)");
  if (is_compact_plan(o.plan)) return validate_compact_command(o.plan, o.map, unknown_cells(o), o.show);
  const PlanFile plan = read_plan_file(o.plan);
  const Grid grid = load_grid(o);
  const std::string grid_name = o.map.empty() ? o.config + "'s graph" : o.map;
  if (plan.width != grid.width() || plan.height != grid.height())
    return report_error(static_cast<int>(Code::InputError),
                        o.plan + ": plan is for a " + std::to_string(plan.width) + "x" +
                            std::to_string(plan.height) + " map, " + grid_name + " is " +
                            std::to_string(grid.width()) + "x" + std::to_string(grid.height()));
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
  cmd->add_option("plan", o->plan, "plan file (JSON) written by taut plan")->required();
  cmd->add_option("--map", o->map, "the map the plan is for (MovingAI .map or ROS map_server .yaml)");
  cmd->add_option("--unknown", o->unknown, "how a ROS map's unknown cells count (default blocked)")
      ->check(CLI::IsMember({"blocked", "free"}));
  cmd->add_option("--config", o->config,
                  "a pipeline TOML whose graph stage builds the plan's grid (e.g. configs/octomap.toml)");
  add_plugin_path_option(cmd, o->plugin_paths);
  cmd->add_option("--show", o->show, "how many problems to list (default 10)");
  cmd->callback([o, &exit_code] { exit_code = run_validate(*o); });
}

}  // namespace taut::cli
