#include "plan_map.hpp"

#include <filesystem>

#include "interrupt.hpp"
#include "plugin_path_option.hpp"
#include "taut/core/status.hpp"
#include "taut/io/map_file.hpp"
#include "taut/runtime/pipeline.hpp"

namespace taut::cli {

namespace fs = std::filesystem;

namespace {

bool is_octomap(const std::string& path) {
  const std::string ext = fs::path(path).extension().string();
  return ext == ".bt" || ext == ".ot";
}

UnknownCells unknown_cells(const PlanMapOptions& o) {
  return o.unknown == "free" ? UnknownCells::Free : UnknownCells::Blocked;
}

bool is_file(const fs::path& p) {
  std::error_code ec;
  return fs::is_regular_file(p, ec);
}

}  // namespace

std::string recorded_map_path(const std::string& command, const std::string& plan_path,
                              const std::string& recorded) {
  if (recorded.empty())
    throw Error(Code::UsageError, command + ": " + plan_path + " records no map: give --map M.map");
  const fs::path beside = fs::path(plan_path).parent_path() / recorded;
  if (fs::path(recorded).is_relative() && is_file(beside)) return beside.string();
  if (is_file(recorded)) return recorded;
  const bool two = fs::path(recorded).is_relative() && beside.lexically_normal() != fs::path(recorded).lexically_normal();
  throw Error(Code::InputError, command + ": " + plan_path + " was made on map " + recorded + ", which is not " +
                                    (two ? "at " + beside.string() + " nor at " + recorded : "there") +
                                    ": give --map M.map");
}

PlanGrid load_plan_grid(const std::string& command, const std::string& plan_path, const std::string& recorded,
                        const PlanMapOptions& o) {
  if (o.config.empty()) {
    if (!o.map.empty()) return {read_map(o.map, unknown_cells(o)), o.map};
    if (is_octomap(recorded))
      throw Error(Code::UsageError, command + ": " + plan_path + " was made on a slice of " + recorded +
                                        ": give --config C.toml, the pipeline that sliced it");
    const std::string path = recorded_map_path(command, plan_path, recorded);
    return {read_map(path, unknown_cells(o)), path};
  }
  if (!o.unknown.empty())
    throw Error(Code::UsageError, command + ": --unknown is for a ROS --map; the graph stage of " + o.config +
                                      " has its own `unknown` key");
  Registry registry;
  add_plugin_paths(registry, o.plugin_paths);
  Pipeline pipeline = Pipeline::from_file(o.config, registry);
  std::string map = o.map;
  if (map.empty() && !pipeline.has_graph_stage()) map = recorded_map_path(command, plan_path, recorded);
  Grid grid = pipeline.build_graph({map}, pipeline.deadline(interrupt_flag()));
  return {std::move(grid), map.empty() ? o.config + "'s graph" : map};
}

void add_plan_map_options(CLI::App* cmd, PlanMapOptions& o) {
  cmd->add_option("--map", o.map,
                  "the map the plan is for, MovingAI .map or ROS map_server .yaml (default: the map the plan records)");
  cmd->add_option("--unknown", o.unknown, "how a ROS map's unknown cells count (default blocked)")
      ->check(CLI::IsMember({"blocked", "free"}));
  cmd->add_option("--config", o.config,
                  "a pipeline TOML whose graph stage builds the plan's grid (e.g. configs/octomap.toml)");
  add_plugin_path_option(cmd, o.plugin_paths);
}

}  // namespace taut::cli
