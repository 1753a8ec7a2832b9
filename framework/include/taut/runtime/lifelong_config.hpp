#pragma once
// The lifelong config (configs/lifelong.toml): a pipeline file with three
// more tables.
//
//   [runner]
//   window = 5            # w: steps planned per window (1..10000)
//   replan_every = 5      # h: steps executed per window (1..w)
//   replan_early = "goal" # "off", "assign" or "goal" (see runner.hpp)
//   park_idle = true      # idle agents leave errand cells and aisles
//   stall_steps = 100     # no progress for this long counts as a stall
//   escape_steps = 10     # a busy agent this long without progress detours (0, the default: off)
//   escape_for = 10       # steps of such a detour
//   escape_detour = true  # false: only yield (lowest priority), keep the goal
//   connectivity = 8      # of the runner's distances; match the generator
//   table_cache_mb = 256  # the runner's distance tables (finite, at most 1048576)
//   steps = 1000          # default length of a run (1..100000000)
//   problem = "..."       # LoRR problem `taut run` uses without --problem/--map
//   [tasks]               # the task source: type plus its keys
//   type = "lorr"         # built in: lorr, random, timed_file
//   [assigner]
//   type = "greedy"
//   [pipeline] ...        # and the stages, as in any pipeline file
//
// Errors throw Error(ConfigError or PluginError) with file:line:col. Every
// value that sizes an allocation has a bound (LifelongLimits); past it a key
// is a ConfigError and `taut run`'s flag a UsageError.
#include <cstdint>
#include <memory>
#include <string>
#include <variant>
#include <vector>

#include "taut/plugin/task_assigner.hpp"
#include "taut/plugin/task_source.hpp"
#include "taut/runtime/pipeline.hpp"
#include "taut/runtime/runner.hpp"

namespace taut {

// The bounds of the values that size what a run allocates.
struct LifelongLimits {
  static constexpr std::int64_t kMaxWindow = 10000;          // [runner] window, replan_every, stall/escape steps
  static constexpr std::int64_t kMaxSteps = 100000000;       // [runner] steps, taut run --steps
  static constexpr double kMaxTableCacheMb = 1048576.0;      // [runner] table_cache_mb (1 TB)
  static constexpr double kMaxRate = 10000.0;                // "random": rate, --rate (tasks per step)
  static constexpr std::int64_t kMaxPool = 1000000;          // "random": pool (open tasks)
  static constexpr std::int64_t kMaxErrands = 1000;          // "random": errands, --errands (per task)
  static constexpr double kMaxReveal = 1000.0;               // "lorr": reveal / numTasksReveal (x agents)
};

// A value set from the command line: [table] key = value. `taut run` sets
// only [tasks] type (a different type clears the table's keys); the values
// it gives a source travel in TaskSourceContext::overrides.
struct ConfigOverride {
  std::string table;
  std::string key;
  std::variant<std::string, double, std::int64_t, bool> value;
};

struct LifelongConfig {
  std::string path;
  RunnerOptions runner;
  std::int64_t steps = 1000;
  Pipeline pipeline;
  std::shared_ptr<TaskSource> source;
  std::shared_ptr<TaskAssigner> assigner;
  std::string source_type;  // [tasks] type, after the overrides
};

// [runner] problem, resolved against the config's folder ("" if none).
TAUT_API std::string lifelong_default_problem(const std::string& path);

TAUT_API LifelongConfig load_lifelong_config(const std::string& path, Registry& registry,
                                             const std::vector<ConfigOverride>& overrides = {});

}  // namespace taut
