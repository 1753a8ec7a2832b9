// taut run: a lifelong task stream through the receding-horizon runner.
#include <malloc.h>

#include <filesystem>
#include <iostream>
#include <optional>
#include <random>
#include <unordered_set>

#include "commands.hpp"
#include "config_locator.hpp"
#include "interrupt.hpp"
#include "run_report.hpp"
#include "taut/io/compact_plan.hpp"
#include "taut/io/instance.hpp"
#include "taut/io/lorr.hpp"
#include "taut/runtime/lifelong_config.hpp"

namespace taut::cli {

namespace {

struct RunOptions {
  std::string problem, map, tasks, config, out, csv;
  std::optional<int> agents;
  std::optional<std::int64_t> steps;
  std::optional<double> rate;
  std::optional<int> errands;
  std::uint64_t seed = 0;
  bool quiet = false;
  std::vector<std::string> plugin_paths;
};

[[noreturn]] void fail(Code c, const std::string& m) { throw Error(c, m); }

// `extra` more starts, seeded, on free cells of the largest component not
// used yet.
void draw_starts(const Grid& grid, std::vector<CellId>& starts, int total, std::uint64_t seed) {
  const std::vector<int> comp = connected_components(grid);
  std::vector<std::size_t> size;
  for (int l : comp)
    if (l >= 0) {
      if (size.size() <= std::size_t(l)) size.resize(std::size_t(l) + 1, 0);
      ++size[std::size_t(l)];
    }
  const int largest = int(std::max_element(size.begin(), size.end()) - size.begin());
  std::unordered_set<CellId> used(starts.begin(), starts.end());
  std::vector<CellId> pool;
  for (CellId c = 0; c < CellId(grid.size()); ++c)
    if (comp[c] == largest && !used.count(c)) pool.push_back(c);
  if (pool.size() < std::size_t(total) - starts.size())
    fail(Code::InputError, "--agents " + std::to_string(total) + ": the map has room for only " +
                               std::to_string(starts.size() + pool.size()) + " agents");
  std::mt19937_64 rng(seed * 0x9E3779B97F4A7C15ull + 0x5EED);
  for (std::size_t k = 0; starts.size() < std::size_t(total); ++k) {  // partial Fisher-Yates
    const std::size_t j = k + std::size_t(rng() % (pool.size() - k));
    std::swap(pool[k], pool[j]);
    starts.push_back(pool[k]);
  }
}

// A lifelong run allocates and frees many same-sized distance tables (a few
// hundred KB each): keep freed memory in the heap for the next table instead
// of unmapping it and faulting fresh pages in (docs/lifelong.md, "Memory").
void keep_freed_memory() {
  mallopt(M_MMAP_THRESHOLD, 64 << 20);
  mallopt(M_TRIM_THRESHOLD, 1 << 30);
}

int run_lifelong(const RunOptions& o) {
  keep_freed_memory();
  if (!o.problem.empty() && !o.map.empty())
    fail(Code::UsageError, "run: give either --problem P.json or --map M.map, not both");
  // Without --tasks, the config's [tasks] table (a custom source) serves the map.
  if (!o.map.empty() && !o.agents) fail(Code::UsageError, "run: --map needs --agents N");
  if (o.agents && *o.agents <= 0) fail(Code::UsageError, "run: --agents must be positive");
  if (o.steps && *o.steps <= 0) fail(Code::UsageError, "run: --steps must be positive");
  if (o.rate && !(*o.rate >= 0.0)) fail(Code::InputError, "--rate " + std::to_string(*o.rate) + ": must be >= 0");
  if (o.errands && *o.errands < 1) fail(Code::InputError, "--errands: must be >= 1");
  const std::string config = o.config.empty() ? locate_config("lifelong.toml") : o.config;

  Registry registry;
  for (const std::string& dir : o.plugin_paths) registry.add_search_path(dir);
  std::string problem_path = o.problem;
  if (problem_path.empty() && o.map.empty()) {
    // The config's default problem ([runner] problem, relative to the file).
    problem_path = lifelong_default_problem(config);
    if (problem_path.empty()) fail(Code::UsageError, "run: give --problem P.json or --map M.map");
  }
  std::vector<ConfigOverride> overrides;
  std::optional<LorrProblem> lorr;
  if (!problem_path.empty()) {
    lorr = read_lorr_problem(problem_path);
    overrides.push_back({"tasks", "type", std::string("lorr")});
    overrides.push_back({"tasks", "file", lorr->task_file});
    overrides.push_back({"tasks", "reveal", lorr->num_tasks_reveal});
  } else if (o.tasks == "random") {
    overrides.push_back({"tasks", "type", std::string("random")});
  } else if (!o.tasks.empty()) {
    overrides.push_back({"tasks", "type", std::string("timed_file")});
    overrides.push_back({"tasks", "file", o.tasks});
  }
  if (o.rate) overrides.push_back({"tasks", "rate", *o.rate});
  if (o.errands) overrides.push_back({"tasks", "errands", std::int64_t(*o.errands)});
  LifelongConfig c = load_lifelong_config(config, registry, overrides);
  const std::string map = lorr ? lorr->map_file : o.map;
  const Grid grid = c.pipeline.build_graph({map}, Deadline::never());

  std::vector<CellId> starts;
  if (lorr) {
    starts = read_lorr_agents(lorr->agent_file, grid);
    const int want = o.agents.value_or(std::min<int>(lorr->team_size, int(starts.size())));
    if (want < int(starts.size())) starts.resize(std::size_t(want));
    else if (want > int(starts.size())) draw_starts(grid, starts, want, o.seed);
  } else {
    draw_starts(grid, starts, *o.agents, o.seed);
  }
  std::vector<Agent> agents;
  for (std::size_t i = 0; i < starts.size(); ++i) agents.push_back({int(i), c.pipeline.settings().radius});
  const std::int64_t steps = o.steps.value_or(c.steps);
  if (Status st = c.source->start({&grid, map, agents.size(), o.seed}); !st.ok()) fail(st.code, st.message);

  // Outputs: compact unless the name ends in .json (converted at the end).
  const bool json = o.out.size() > 5 && o.out.substr(o.out.size() - 5) == ".json";
  const std::string compact = json ? o.out + ".compact" : o.out;
  std::unique_ptr<CompactPlanWriter> writer;
  if (!o.out.empty()) {
    CompactPlanHeader h{grid.name, grid.width(), grid.height(), agents, {}};
    for (CellId s : starts) h.starts.push_back(grid.cell(s));
    writer = std::make_unique<CompactPlanWriter>(compact, h);
  }
  RunReport report(std::move(writer), o.csv, steps, o.quiet);
  Runner runner(c.pipeline, grid, *c.source, *c.assigner, c.runner);
  RunStats stats;
  const Deadline deadline(Deadline::Clock::time_point::max(), interrupt_flag());
  const Status st = runner.run(agents, starts, steps, o.seed, deadline, report, stats);
  const bool stopped = st.code == Code::Cancelled || st.code == Code::Timeout;
  if (!st.ok() && !stopped) fail(st.code, st.describe());
  const Stats summary = report.summary(stats, agents.size());
  report.finish(summary);
  if (json) {
    compact_plan_to_json(compact, o.out);
    std::filesystem::remove(compact);
  }
  if (!o.quiet) std::cout << report.text(summary, stats) << '\n';
  if (stopped) return report_error(int(st.code), "run " + std::string(code_name(st.code)) + ": " + st.message +
                                                     (o.out.empty() ? "" : "; executed steps written"));
  return 0;
}

}  // namespace

void add_run_command(CLI::App& app, int& exit_code) {
  auto o = std::make_shared<RunOptions>();
  CLI::App* cmd = app.add_subcommand("run", "Serve a lifelong task stream (receding-horizon windows)");
  cmd->add_option("--problem", o->problem, "LoRR problem JSON (map, agents and task files)");
  cmd->add_option("--map", o->map, "MovingAI .map or ROS .yaml (with --agents; tasks from --tasks or the config's [tasks])");
  cmd->add_option("--agents", o->agents, "number of agents (beyond the agents file: extra starts drawn, seeded)");
  cmd->add_option("--tasks", o->tasks, "\"random\" or a timed task file (see README)");
  cmd->add_option("--steps", o->steps, "steps to run (default: the config's runner.steps)");
  cmd->add_option("--config", o->config, "lifelong config TOML (default: configs/lifelong.toml)");
  cmd->add_option("--seed", o->seed, "seed for drawn starts, random tasks and tie-breaking (default 0)");
  cmd->add_option("--rate", o->rate, "random tasks: new tasks per step");
  cmd->add_option("--errands", o->errands, "random tasks: errands per task");
  cmd->add_option("--out", o->out, "executed trajectories: .json (taut-plan) or any other name (compact form)");
  cmd->add_option("--csv", o->csv, "one row per step");
  cmd->add_option("--plugin-path", o->plugin_paths, "extra plugin folder (repeatable)");
  cmd->add_flag("--quiet,-q", o->quiet, "no progress and no summary");
  cmd->callback([o, &exit_code] { exit_code = run_lifelong(*o); });
}

}  // namespace taut::cli
