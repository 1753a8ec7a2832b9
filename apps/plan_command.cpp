// taut plan: one query through a pipeline, written as a plan file.
#include <cstdio>
#include <iostream>
#include <optional>
#include <sstream>

#include "commands.hpp"
#include "config_locator.hpp"
#include "keep_invalid.hpp"
#include "render/mapf_vis_file.hpp"
#include "taut/io/instance.hpp"
#include "taut/io/movingai.hpp"
#include "taut/io/plan_file.hpp"
#include "taut/runtime/pipeline.hpp"

namespace taut::cli {

namespace {

struct PlanOptions {
  std::string map, scen, config, out;
  std::string format = "json";
  int agents = 0;
  int random = 0;
  std::optional<double> radius;
  std::optional<double> time_limit;
  std::uint64_t seed = 0;
  bool quiet = false;
  bool keep_invalid = false;
};

PlanFile to_plan_file(const Grid& grid, const Query& q, const PipelineResult& r) {
  PlanFile f;
  f.map = grid.name;
  f.width = grid.width();
  f.height = grid.height();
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

std::string summary(const Query& q, const PipelineResult& r) {
  std::ostringstream os;
  os.precision(6);
  os << (r.solved ? "solved" : "not solved") << ": " << q.size() << " agents, makespan "
     << r.stats.at("makespan") << ", sum of costs " << r.stats.at("sum_of_costs") << ", length "
     << r.stats.at("length") << "; " << r.total_ms << " ms (";
  for (std::size_t i = 0; i < r.timings.size(); ++i)
    os << (i ? ", " : "") << r.timings[i].stage << " " << r.timings[i].ms;
  os << ")";
  return os.str();
}

int run_plan(const PlanOptions& o) {
  if (o.scen.empty() == (o.random == 0))
    return report_error(static_cast<int>(Code::UsageError),
                        "plan: give either --scen S.scen --agents N or --random N");
  if (!o.scen.empty() && o.agents <= 0)
    return report_error(static_cast<int>(Code::UsageError), "plan: --scen needs --agents N (N > 0)");
  if (o.random < 0)
    return report_error(static_cast<int>(Code::UsageError), "plan: --random needs N > 0");
  Registry registry;
  Pipeline pipeline = Pipeline::from_file(o.config.empty() ? locate_config("default.toml") : o.config,
                                          registry);
  if (o.map.empty() && !pipeline.has_graph_stage())
    return report_error(static_cast<int>(Code::UsageError),
                        "plan: --map is required (the pipeline has no graph stage)");
  const double radius = o.radius.value_or(pipeline.settings().radius);
  if (!(radius > 0.0 && radius < 0.5))
    return report_error(static_cast<int>(Code::UsageError), "plan: --radius must be in (0, 0.5)");
  const Deadline deadline = o.time_limit ? Deadline::in_seconds(*o.time_limit) : Deadline::never();
  const Grid grid = pipeline.build_graph({o.map}, deadline);
  Query q = o.scen.empty() ? random_query(grid, o.random, radius, o.seed)
                           : query_from_scenario(grid, read_scenario(o.scen), o.agents, radius);
  q.seed = o.seed;
  const PipelineResult r = pipeline.run(grid, q, deadline);
  const bool plan_usable = r.status.ok() || r.status.code == Code::NoSolution;
  if (plan_usable && !o.out.empty() && o.format == "mapf-vis") render::write_mapf_vis_file(grid, r.raw, o.out);
  else if (plan_usable && !o.out.empty()) write_plan_file(to_plan_file(grid, q, r), o.out);
  if (o.keep_invalid && r.status.code == Code::InvalidPlan && !o.out.empty())
    write_invalid_plan(to_plan_file(grid, q, r), r.validation, o.out);
  if (plan_usable && !o.quiet) std::cout << summary(q, r) << '\n';
  if (!r.status.ok()) return report_error(static_cast<int>(r.status.code), r.status.describe());
  return 0;
}

}  // namespace

void add_plan_command(CLI::App& app, int& exit_code) {
  auto o = std::make_shared<PlanOptions>();
  CLI::App* cmd = app.add_subcommand("plan", "Plan one multi-agent query through a pipeline");
  cmd->add_option("--map", o->map, "MovingAI .map file (unless the pipeline has a graph stage)");
  cmd->add_option("--scen", o->scen, "MovingAI .scen file: plan its first --agents entries");
  cmd->add_option("--agents", o->agents, "number of scenario entries to plan");
  cmd->add_option("--random", o->random, "plan N random start/goal pairs instead of a scenario");
  cmd->add_option("--config", o->config, "pipeline TOML (default: configs/default.toml)");
  cmd->add_option("--radius", o->radius, "agent radius in cells, in (0, 0.5) (default: the pipeline's)");
  cmd->add_option("--seed", o->seed, "seed for --random and the planners' tie-breaking (default 0)");
  cmd->add_option("--time-limit", o->time_limit, "seconds for the whole run (default: the pipeline's)");
  cmd->add_option("--out", o->out, "write the plan file (JSON) here");
  cmd->add_option("--format", o->format, "json (default) or mapf-vis: the raw grid plan as t:(x,y),... lines")
      ->check(CLI::IsMember({"json", "mapf-vis"}));
  cmd->add_flag("--quiet,-q", o->quiet, "print nothing on success");
  cmd->add_flag("--keep-invalid", o->keep_invalid, "write a plan that fails validation too (exit 11)");
  cmd->callback([o, &exit_code] { exit_code = run_plan(*o); });
}

}  // namespace taut::cli
