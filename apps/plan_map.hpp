#pragma once
// The grid a plan file is checked or drawn on (taut validate, taut render):
// --map, the graph stage of a pipeline (--config, e.g. an OctoMap slice), or,
// when neither names it, the map the plan records, looked for beside the plan
// file first and then as recorded. The caller checks it is the plan's map
// (size and hash, check_plan_map). A ROS map_server .yaml is read with its
// unknown cells as --unknown says (blocked unless "free").
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "taut/core/grid.hpp"

namespace taut::cli {

struct PlanMapOptions {
  std::string map;                        // --map
  std::string config;                     // --config
  std::vector<std::string> plugin_paths;  // --plugin-path
  std::string unknown;                    // --unknown: "blocked", "free" or "" (not given: blocked)
};

// Adds --map, --config, --plugin-path and --unknown to `cmd`.
void add_plan_map_options(CLI::App* cmd, PlanMapOptions& options);

struct PlanGrid {
  Grid grid;
  std::string name;  // for messages: the map file, or "C.toml's graph"
};

// `command` names the subcommand in messages; `recorded` is the plan's "map".
// Throws Error(InputError) when the recorded map is not found, and
// Error(UsageError) when it cannot be read without --config (an OctoMap), or
// when --unknown is given with --config (the graph stage has its own key).
PlanGrid load_plan_grid(const std::string& command, const std::string& plan_path, const std::string& recorded,
                        const PlanMapOptions& options);

// The recorded map's path: beside the plan if it is there, else as recorded.
// Throws Error(InputError) naming both places when it is in neither.
std::string recorded_map_path(const std::string& command, const std::string& plan_path,
                              const std::string& recorded);

}  // namespace taut::cli
