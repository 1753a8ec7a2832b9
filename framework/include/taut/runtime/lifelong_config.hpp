#pragma once
// The lifelong config (configs/lifelong.toml): a pipeline file with three
// more tables.
//
//   [runner]
//   window = 5            # w: steps planned per window
//   replan_every = 5      # h: steps executed per window (1..w)
//   replan_early = "goal" # "off", "assign" or "goal" (see runner.hpp)
//   park_idle = true      # idle agents leave errand cells and aisles
//   stall_steps = 100     # no progress for this long counts as a stall
//   escape_steps = 10     # a busy agent this long without progress detours (0, the default: off)
//   escape_for = 10       # steps of such a detour
//   escape_detour = true  # false: only yield (lowest priority), keep the goal
//   connectivity = 8      # of the runner's distances; match the generator
//   table_cache_mb = 256  # the runner's distance tables
//   steps = 1000          # default length of a run
//   problem = "..."       # LoRR problem `taut run` uses without --problem/--map
//   [tasks]               # the task source: type plus its keys
//   type = "lorr"         # built in: lorr, random, timed_file
//   [assigner]
//   type = "greedy"
//   [pipeline] ...        # and the stages, as in any pipeline file
//
// Errors throw Error(ConfigError or PluginError) with file:line:col.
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

// A value set from the command line: [table] key = value.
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
};

// [runner] problem, resolved against the config's folder ("" if none).
TAUT_API std::string lifelong_default_problem(const std::string& path);

TAUT_API LifelongConfig load_lifelong_config(const std::string& path, Registry& registry,
                                             const std::vector<ConfigOverride>& overrides = {});

}  // namespace taut
