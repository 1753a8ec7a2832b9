// taut plan: one query through a pipeline, written as a plan file. The run
// has one deadline (the pipeline's time_limit, or --time-limit, which wins)
// and Ctrl-C cancels it (exit 21); a plan is written only when the validator
// passed it.
#include <sys/resource.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <optional>
#include <sstream>

#include <toml++/toml.h>

#include "commands.hpp"
#include "config_locator.hpp"
#include "elapsed_ticker.hpp"
#include "keep_invalid.hpp"
#include "map_flag.hpp"
#include "render/mapf_vis_file.hpp"
#include "interrupt.hpp"
#include "path_clash.hpp"
#include "plugin_path_option.hpp"
#include "seed_option.hpp"
#include "to_plan_file.hpp"
#include "taut/io/instance.hpp"
#include "taut/io/map_file.hpp"
#include "taut/io/movingai.hpp"
#include "taut/io/plan_file.hpp"
#include "taut/runtime/pipeline.hpp"

namespace taut::cli {

namespace {

struct PlanOptions {
  std::string map, scen, config, out;
  std::string format = "json";
  std::string units = "cells";  // of the written paths: "cells" or "m" (the map frame's metres)
  std::string unknown;  // a ROS map's unknown cells: "blocked" or "free" ("" = the graph stage's say)
  std::vector<std::string> plugin_paths;
  int agents = 0;
  int random = 0;
  std::optional<double> radius;
  std::optional<double> time_limit;
  std::uint64_t seed = 0;
  bool quiet = false;
  bool keep_invalid = false;
};

// The process's peak resident memory so far, in MiB (Linux: ru_maxrss in KiB).
double peak_memory_mb() {
  struct rusage usage {};
  if (::getrusage(RUSAGE_SELF, &usage) != 0) return 0.0;
  return static_cast<double>(usage.ru_maxrss) / 1024.0;
}

double stat_or_nan(const Stats& s, const char* key) {
  const auto it = s.find(key);
  return it == s.end() ? std::nan("") : it->second;
}

std::string summary(const Query& q, const PipelineResult& r) {
  std::ostringstream os;
  os.precision(6);
  os << (r.solved ? "solved" : "not solved") << ": " << q.size() << " agents, makespan "
     << stat_or_nan(r.stats, "makespan") << ", sum of costs " << stat_or_nan(r.stats, "sum_of_costs")
     << ", length " << stat_or_nan(r.stats, "length") << "; " << r.total_ms << " ms (";
  for (std::size_t i = 0; i < r.timings.size(); ++i)
    os << (i ? ", " : "") << r.timings[i].stage << " " << r.timings[i].ms;
  os << ")";
  return os.str();
}

// A lifelong config (one with [tasks] or [runner]) is `taut run`'s, not a
// pipeline for one plan: refused with a usage error saying so.
void refuse_lifelong_config(const std::string& path) {
  toml::table doc;
  try {
    doc = toml::parse_file(path);
  } catch (const std::exception&) {
    return;  // not readable as TOML: Pipeline::from_file says why
  }
  for (const char* table : {"tasks", "runner"})
    if (doc[table].as_table())
      throw Error(Code::UsageError, "plan: " + path + " is a lifelong config (it has [" + table +
                                        "]): run it with taut run --config " + path);
}

// --config (a path or a bundled name), or the default pipeline.
std::string config_path(const PlanOptions& o) {
  return o.config.empty() ? locate_config("default.toml") : locate_named_config(o.config);
}

Pipeline load_pipeline(const PlanOptions& o, Registry& registry) {
  const std::string path = config_path(o);
  std::error_code ec;
  if (std::filesystem::is_regular_file(path, ec)) refuse_lifelong_config(path);
  return Pipeline::from_file(path, registry);
}

// "plan (graph, generator, smoother, resolver)": the stages the ticker's line names.
std::string ticker_title(const Pipeline& pipeline) {
  std::string stages;
  for (const std::string& id : pipeline.stage_ids()) stages += (stages.empty() ? "" : ", ") + id;
  return "plan (" + stages + ")";
}

// The message of a failed run; an invalid plan says how to keep it.
std::string failure_message(const PlanOptions& o, const PipelineResult& r) {
  std::string m = r.status.describe();
  if (r.status.code == Code::InvalidPlan && !o.keep_invalid)
    m += " (--keep-invalid --out F writes the plan anyway, with what the validator found)";
  return m;
}

int run_plan(const PlanOptions& o) {
  if (o.scen.empty() == (o.random == 0))
    return report_error(static_cast<int>(Code::UsageError),
                        "plan: give either --scen S.scen --agents N or --random N");
  if (!o.scen.empty() && o.agents <= 0)
    return report_error(static_cast<int>(Code::UsageError), "plan: --scen needs --agents N (N > 0)");
  if (o.out == "-" && o.format != "mapf-vis")
    return report_error(static_cast<int>(Code::UsageError), "plan: --out - (standard output) is for --format mapf-vis");
  if (o.random < 0)
    return report_error(static_cast<int>(Code::UsageError), "plan: --random needs N > 0");
  if (o.units == "m" && o.format == "mapf-vis")
    return report_error(static_cast<int>(Code::UsageError), "plan: --units m is for the JSON plan file (mapf-vis is cells)");
  refuse_path_clashes("plan", {{"--out", o.out}}, {{"--map", o.map}, {"--scen", o.scen}, {"--config", o.config}});
  Registry registry;
  add_plugin_paths(registry, o.plugin_paths);
  Pipeline pipeline = load_pipeline(o, registry);
  if (o.time_limit) {
    try {
      pipeline.set_time_limit(*o.time_limit);
    } catch (const Error&) {
      return report_error(static_cast<int>(Code::UsageError),
                          "plan: --time-limit must be a positive number of seconds");
    }
  }
  if (o.map.empty() && !pipeline.has_graph_stage())
    return report_error(static_cast<int>(Code::UsageError),
                        "plan: --map is required (the pipeline has no graph stage)");
  refuse_ignored_map(o.map, config_path(o), pipeline);
  const double radius = o.radius.value_or(pipeline.settings().radius);
  if (!(radius > 0.0 && radius < 0.5))
    return report_error(static_cast<int>(Code::UsageError), "plan: --radius must be in (0, 0.5)");
  if (!o.unknown.empty() && pipeline.has_graph_stage())
    return report_error(static_cast<int>(Code::UsageError),
                        "plan: --unknown is for --map; the pipeline's graph stage has its own `unknown` key");
  const Deadline deadline = pipeline.deadline(interrupt_flag());
  std::optional<ElapsedTicker> ticker;
  ticker.emplace(ticker_title(pipeline), pipeline.settings().time_limit, !o.quiet);
  const Grid grid = o.unknown.empty() ? pipeline.build_graph({o.map}, deadline)
                                      : read_map(o.map, o.unknown == "free" ? UnknownCells::Free : UnknownCells::Blocked);
  Query q = o.scen.empty() ? random_query(grid, o.random, radius, o.seed)
                           : query_from_scenario(grid, read_scenario(o.scen), o.agents, radius);
  q.seed = o.seed;
  PipelineResult r = pipeline.run(grid, q, deadline);
  ticker.reset();  // its line erased before anything else is printed
  // Only a validated plan is written: solved, or the partial plan of a
  // generator that gave up (exit 10). Nothing after Ctrl-C.
  const bool plan_usable = r.validated && !interrupted();
  if (interrupted() && r.status.ok()) r.status = Status::error(Code::Cancelled, "cancelled");
  r.stats["peak_memory_mb"] = peak_memory_mb();
  if (plan_usable && !o.out.empty() && o.format == "mapf-vis") render::write_mapf_vis_file(grid, r.raw, o.out);
  else if (plan_usable && !o.out.empty()) write_plan_file(to_plan_file(grid, o.map, q, r, o.units == "m"), o.out);
  if (o.keep_invalid && r.status.code == Code::InvalidPlan && !o.out.empty() && !interrupted())
    write_invalid_plan(to_plan_file(grid, o.map, q, r, o.units == "m"), r.validation, o.out);
  // With the plan on standard output (--out -), the summary goes to standard error.
  if (plan_usable && !o.quiet) (o.out == "-" ? std::cerr : std::cout) << summary(q, r) << '\n';
  if (!r.status.ok()) return report_error(static_cast<int>(r.status.code), failure_message(o, r));
  return 0;
}

}  // namespace

void add_plan_command(CLI::App& app, int& exit_code) {
  auto o = std::make_shared<PlanOptions>();
  CLI::App* cmd = app.add_subcommand("plan", "Plan one multi-agent query through a pipeline");
  cmd->add_option("--map", o->map, "MovingAI .map or ROS map_server .yaml (unless the pipeline has a graph stage)");
  cmd->add_option("--unknown", o->unknown, "how a ROS map's unknown cells plan (default blocked)")
      ->check(CLI::IsMember({"blocked", "free"}));
  cmd->add_option("--scen", o->scen, "MovingAI .scen file: plan its first --agents entries");
  cmd->add_option("--agents", o->agents, "number of scenario entries to plan");
  cmd->add_option("--random", o->random, "plan N random start/goal pairs instead of a scenario");
  cmd->add_option("--config", o->config,
                  "pipeline: a bundled name (default, raw, ...) or a .toml path (default: configs/default.toml)");
  cmd->add_option("--radius", o->radius, "agent radius in cells, in (0, 0.5) (default: the pipeline's)");
  cmd->add_option("--seed", o->seed, "seed for --random and the planners' tie-breaking (default 0)")
      ->check(non_negative_integer());
  cmd->add_option("--time-limit", o->time_limit,
                  "seconds for the whole run; overrides the pipeline's time_limit (default: its)");
  cmd->add_option("--out", o->out, "write the plan file (JSON) here; with --format mapf-vis, - is standard output");
  cmd->add_option("--units", o->units,
                  "paths in plan coordinates (cells, default) or metres in the map frame (m: a ROS map's resolution and origin)")
      ->check(CLI::IsMember({"cells", "m"}));
  cmd->add_option("--format", o->format, "json (default) or mapf-vis: the raw grid plan as t:(x,y),... lines")
      ->check(CLI::IsMember({"json", "mapf-vis"}));
  add_plugin_path_option(cmd, o->plugin_paths);
  cmd->add_flag("--quiet,-q", o->quiet, "print nothing on success");
  cmd->add_flag("--keep-invalid", o->keep_invalid, "write a plan that fails validation too (exit 11)");
  cmd->callback([o, &exit_code] { exit_code = run_plan(*o); });
}

}  // namespace taut::cli
