// taut run: a lifelong task stream through the receding-horizon runner.
#include <malloc.h>

#include <cmath>
#include <filesystem>
#include <iostream>
#include <optional>
#include <random>
#include <sstream>
#include <unordered_set>

#include "commands.hpp"
#include "config_locator.hpp"
#include "interrupt.hpp"
#include "map_flag.hpp"
#include "plugin_path_option.hpp"
#include "execution_flags.hpp"
#include "path_clash.hpp"
#include "run_report.hpp"
#include "seed_option.hpp"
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
  std::optional<std::int64_t> errands;
  std::uint64_t seed = 0;
  bool quiet = false;
  std::vector<std::string> plugin_paths;
  ExecutionFlags floor;  // delays and floor events
};

[[noreturn]] void fail(Code c, const std::string& m) { throw Error(c, m); }

std::string number(double v) {
  std::ostringstream os;
  os << v;
  return os.str();
}

// `extra` more starts, seeded, on free cells of the largest component not
// used yet.
void draw_starts(const Grid& grid, std::vector<CellId>& starts, int total, std::uint64_t seed) {
  std::unordered_set<CellId> used(starts.begin(), starts.end());
  std::vector<CellId> pool;
  for (CellId c : largest_component(grid))
    if (!used.count(c)) pool.push_back(c);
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

// The flags on their own, before anything is read: usage errors (33) with
// the bounds of LifelongLimits.
void check_flags(const RunOptions& o) {
  using L = LifelongLimits;
  if (!o.problem.empty() && !o.map.empty())
    fail(Code::UsageError, "run: give either --problem P.json or --map M.map, not both");
  // Without --tasks, the config's [tasks] table (a custom source) serves the map.
  if (!o.map.empty() && !o.agents) fail(Code::UsageError, "run: --map needs --agents N");
  if (o.agents && *o.agents <= 0) fail(Code::UsageError, "run: --agents must be positive");
  if (o.steps && (*o.steps <= 0 || *o.steps > L::kMaxSteps))
    fail(Code::UsageError,
         "run: --steps " + std::to_string(*o.steps) + ": must be in [1, " + std::to_string(L::kMaxSteps) + "]");
  if (o.rate && !(*o.rate >= 0.0 && *o.rate <= L::kMaxRate))  // NaN and inf too
    fail(Code::UsageError, "run: --rate " + number(*o.rate) + ": must be in [0, " +
                               std::to_string(std::int64_t(L::kMaxRate)) + "] (tasks per step)");
  if (o.errands && (*o.errands < 1 || *o.errands > L::kMaxErrands))
    fail(Code::UsageError, "run: --errands " + std::to_string(*o.errands) + ": must be in [1, " +
                               std::to_string(L::kMaxErrands) + "] (errands per task)");
}

// What the command line gives the task source: its type (a config override,
// the one key of [tasks] the CLI sets) and the values it passes through the
// source's context instead of writing them into the source's table.
struct TaskChoice {
  std::vector<ConfigOverride> type;
  TaskSourceOverrides values;
};

TaskChoice choose_tasks(const RunOptions& o, const std::optional<LorrProblem>& lorr) {
  TaskChoice t;
  if (lorr) {
    t.type.push_back({"tasks", "type", std::string("lorr")});
    t.values.file = lorr->task_file;
    t.values.reveal = lorr->num_tasks_reveal;
  } else if (o.tasks == "random") {
    t.type.push_back({"tasks", "type", std::string("random")});
  } else if (!o.tasks.empty()) {
    t.type.push_back({"tasks", "type", std::string("timed_file")});
    t.values.file = o.tasks;
  }
  t.values.rate = o.rate;
  t.values.errands = o.errands;
  return t;
}

// --rate and --errands are for the built-in random source: refused, naming
// the flag, for any other (a custom source reads its own keys).
void check_source_takes_flags(const RunOptions& o, const std::string& type, bool lorr) {
  if (type == "random") return;
  const std::string whose = lorr ? "the LoRR problem's task source \"lorr\""
                                 : "the task source \"" + type + "\"";
  for (const auto& [flag, given] : {std::pair{"--rate", o.rate.has_value()}, {"--errands", o.errands.has_value()}})
    if (given)
      fail(Code::UsageError, std::string("run: ") + flag + " is for random tasks (--tasks random); " + whose +
                                 " does not take it" + (lorr ? "" : ": set its keys in the config's [tasks] table"));
}

std::vector<CellId> team_starts(const RunOptions& o, const std::optional<LorrProblem>& lorr, const Grid& grid) {
  std::vector<CellId> starts;
  if (lorr) {
    // --agents overrides teamSize; without it, the agents file must hold teamSize agents.
    starts = o.agents ? read_lorr_agents(lorr->agent_file, grid) : read_lorr_starts(*lorr, grid);
    const int want = o.agents.value_or(int(starts.size()));
    if (want < int(starts.size())) starts.resize(std::size_t(want));
    else if (want > int(starts.size())) draw_starts(grid, starts, want, o.seed);
  } else {
    draw_starts(grid, starts, *o.agents, o.seed);
  }
  return starts;
}

int run_lifelong(const RunOptions& o) {
  keep_freed_memory();
  const std::atomic<bool>* cancel = interrupt_flag();  // Ctrl-C from the start: it also stops reading a long input
  check_flags(o);
  const std::string config = o.config.empty() ? locate_config("lifelong.toml") : locate_named_config(o.config);

  Registry registry;
  add_plugin_paths(registry, o.plugin_paths);
  std::string problem_path = o.problem;
  if (problem_path.empty() && o.map.empty()) {
    // The config's default problem ([runner] problem, relative to the file).
    problem_path = lifelong_default_problem(config);
    if (problem_path.empty()) fail(Code::UsageError, "run: give --problem P.json or --map M.map");
  }
  std::optional<LorrProblem> lorr;
  if (!problem_path.empty()) {
    lorr = read_lorr_problem(problem_path);
    if (!o.quiet)
      for (const std::string& note : lorr->notes) std::cerr << "taut: " << note << '\n';
  }
  TaskChoice tasks = choose_tasks(o, lorr);
  LifelongConfig c = load_lifelong_config(config, registry, tasks.type);
  check_source_takes_flags(o, c.source_type, lorr.has_value());
  refuse_ignored_map(o.map, config, c.pipeline);
  const std::string map = lorr ? lorr->map_file : o.map;
  refuse_path_clashes("run", {{"--out", o.out}, {"--csv", o.csv}},
                      {{"--problem", problem_path}, {"--map", map}, {"--config", config},
                       {"the problem's agents file", lorr ? lorr->agent_file : ""},
                       {"the problem's tasks file", lorr ? lorr->task_file : ""},
                       {"--tasks", o.tasks == "random" ? "" : o.tasks}});
  const Grid grid = c.pipeline.build_graph({map}, Deadline::never());

  const std::vector<CellId> starts = team_starts(o, lorr, grid);
  std::vector<Agent> agents;
  for (std::size_t i = 0; i < starts.size(); ++i) agents.push_back({int(i), c.pipeline.settings().radius});
  const std::int64_t steps = o.steps.value_or(c.steps);
  TaskSourceContext context;
  context.grid = &grid;
  context.map_path = map;
  context.agents = agents.size();
  context.seed = o.seed;
  context.starts = starts;
  context.overrides = tasks.values;
  if (Status st = c.source->start(context); !st.ok())
    fail(st.code, (st.code == Code::ConfigError ? config + ": " : "") + st.message);

  // Outputs: compact unless the name ends in .json (converted at the end).
  const bool json = o.out.size() > 5 && o.out.substr(o.out.size() - 5) == ".json";
  const std::string compact = json ? o.out + ".compact" : o.out;
  std::unique_ptr<CompactPlanWriter> writer;
  if (!o.out.empty()) {
    CompactPlanHeader h{map.empty() ? grid.name : map, grid.width(), grid.height(), agents, {}, map_hash(grid)};
    for (CellId s : starts) h.starts.push_back(grid.cell(s));
    writer = std::make_unique<CompactPlanWriter>(compact, h);
  }
  const Execution floor = make_execution(o.floor, lorr, grid, agents.size(), o.seed);
  if (!o.quiet && !floor.said.empty()) std::cerr << "taut: " << floor.said << '\n';
  RunReport report(std::move(writer), o.csv, steps, o.quiet);
  Runner runner(c.pipeline, grid, *c.source, *c.assigner, c.runner);
  runner.set_delays(floor.delays.get());
  runner.set_events(floor.events);
  RunStats stats;
  const Deadline deadline(Deadline::Clock::time_point::max(), cancel);
  const Status st = runner.run(agents, starts, steps, o.seed, deadline, report, stats);
  report.end_progress();
  const bool stopped = st.code == Code::Cancelled || st.code == Code::Timeout;
  if (!st.ok() && !stopped) fail(st.code, st.describe());
  // Stopped before its first window: an old output is kept, not replaced by an empty run.
  if (stopped && report.windows() == 0)
    return report_error(int(st.code), "run " + std::string(code_name(st.code)) +
                                          " before its first window: nothing written, existing outputs kept");
  const Stats summary = report.summary(stats, agents.size());
  report.finish(summary);
  if (json) {
    compact_plan_to_json(compact, o.out);
    std::filesystem::remove(compact);
  }
  if (!o.quiet) std::cout << report.text(summary, stats) << '\n';
  if (o.floor.compare_no_delays && !stopped) {
    // The same seed, config and events without the delays: what they cost.
    LifelongConfig again = load_lifelong_config(config, registry, tasks.type);
    if (Status s2 = again.source->start(context); !s2.ok()) fail(s2.code, s2.message);
    RunReport quiet(nullptr, "", steps, true);
    Runner plain(again.pipeline, grid, *again.source, *again.assigner, again.runner);
    plain.set_events(floor.events);
    RunStats without;
    const Status s3 = plain.run(agents, starts, steps, o.seed, deadline, quiet, without);
    if (!s3.ok()) fail(s3.code, "the run without delays: " + s3.describe());
    const double with_rate = double(stats.tasks_finished) / double(std::max<std::int64_t>(1, stats.steps));
    const double plain_rate = double(without.tasks_finished) / double(std::max<std::int64_t>(1, without.steps));
    std::cout << "without delays (same seed): " << plain_rate << " tasks per step, CPU ms per step "
              << without.cpu_ms / double(std::max<std::int64_t>(1, without.steps)) << "; with them " << with_rate
              << " (" << (plain_rate > 0.0 ? 100.0 * with_rate / plain_rate : 0.0) << " %)\n";
  }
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
  cmd->add_option("--steps", o->steps, "steps to run, at most 100000000 (default: the config's runner.steps)");
  cmd->add_option("--config", o->config,
                  "lifelong config: a bundled name (lifelong, ...) or a .toml path (default: configs/lifelong.toml)");
  cmd->add_option("--seed", o->seed, "seed for drawn starts, random tasks and tie-breaking (default 0)")
      ->check(non_negative_integer());
  cmd->add_option("--rate", o->rate, "random tasks: new tasks per step, in [0, 10000]");
  cmd->add_option("--errands", o->errands, "random tasks: errands per task, in [1, 1000]");
  cmd->add_option("--out", o->out, "executed trajectories: .json (taut-plan) or any other name (compact form)");
  cmd->add_option("--csv", o->csv, "one row per step");
  add_plugin_path_option(cmd, o->plugin_paths);
  add_execution_flags(cmd, o->floor);
  cmd->add_flag("--quiet,-q", o->quiet, "no progress and no summary");
  cmd->callback([o, &exit_code] { exit_code = run_lifelong(*o); });
}

}  // namespace taut::cli
