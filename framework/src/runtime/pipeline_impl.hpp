#pragma once
// Inside the framework: the configured stages of a Pipeline.
#include <chrono>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "taut/plugin/configuration_generator.hpp"
#include "taut/plugin/conflict_resolver.hpp"
#include "taut/plugin/graph_source.hpp"
#include "taut/plugin/smoother.hpp"
#include "taut/runtime/pipeline.hpp"

namespace taut {

struct Stage {
  std::string id;    // the instance id (its TOML table name)
  std::string type;  // the plugin type
  PluginKind kind;
  std::shared_ptr<Plugin> plugin;
};

struct Pipeline::Impl {
  std::string source;
  PipelineSettings settings;
  std::vector<Stage> stages;  // in run order
  std::shared_ptr<GraphSource> graph;  // the graph stage or the built-in MovingAI source
  std::string graph_id = "graph";
  bool has_graph_stage = false;  // false: the built-in MovingAI source
};

// Names Pipeline's private state for the framework's own files.
struct PipelineAccess {
  using Impl = Pipeline::Impl;
};

// Parses the TOML text and configures every stage (pipeline_builder.cpp).
// Tables named in `foreign_tables` belong to someone else and are skipped.
std::unique_ptr<PipelineAccess::Impl> build_pipeline(const std::string& toml, const std::string& source,
                                               Registry& registry,
                                               const std::vector<std::string>& foreign_tables = {});

// Shared by Pipeline::run and Pipeline::run_window (pipeline.cpp).
using Clock = std::chrono::steady_clock;
double ms_since(Clock::time_point t0);
std::string describe_failure(const ValidationReport& v);
// Starts must stay starts; goals must be reached when `reached_goals`; held
// agents (Query::held) never leave their start cells.
std::string check_endpoints(const Grid& grid, const Query& q, const std::vector<Trajectory>& trajs,
                            bool reached_goals);
// The query the stages see: `query` with the pipeline's lanes, fitted to the
// grid, unless it brings its own.
Query with_lanes(const Grid& grid, const Query& query, const Lanes& lanes);

// What a whole run or a window adds to the one stage loop.
struct StageChecks {
  // After the generator's own contract is checked: what else is wrong with
  // its plan ("" if nothing); may shorten it (a window's commit).
  std::function<std::string(DiscretePlan&)> plan;
  // The problem the smoothers and resolvers see (default: the generator's).
  const Problem* later = nullptr;
  // After each smoother and resolver: what is wrong with the trajectories.
  std::function<std::string(const std::vector<Trajectory>&)> trajectories;
};

// The one stage loop: every stage in order, then the validator, each after a
// deadline check, with stats under the stage's prefix and a timing each.
// Returns true iff every stage ran and the plan validated; otherwise
// r.status says why (Timeout or Cancelled past the deadline).
bool run_stages(std::vector<Stage>& stages, const Problem& problem, const Deadline& deadline,
                const StageChecks& checks, PipelineResult& r);

// Runs one plugin call; turns exceptions into a Status naming the stage.
template <class F>
Status guarded(const std::string& stage, const std::string& type, F&& call) {
  Status st;
  try {
    st = call();
  } catch (const Error& e) {
    st = Status::error(e.code(), e.what());
  } catch (const std::bad_alloc&) {
    st = Status::error(Code::OutOfMemory, "out of memory");
  } catch (const std::exception& e) {
    st = Status::error(Code::PluginError, "plugin '" + type + "' threw: " + e.what());
  } catch (...) {
    st = Status::error(Code::PluginError, "plugin '" + type + "' threw an unknown exception");
  }
  if (!st.ok() && st.stage.empty()) st.stage = stage;
  return st;
}

// Runs a smoother or resolver stage on `trajs` (guarded), then checks that its
// starts stay and its goals are reached.
inline Status run_trajectory_stage(Stage& s, const Problem& problem, const DiscretePlan& raw,
                                   std::vector<Trajectory>& trajs, Stats& stats, const Deadline& deadline) {
  Status st;
  if (s.kind == PluginKind::Smoother) {
    auto* sm = static_cast<Smoother*>(s.plugin.get());
    st = guarded(s.id, s.type, [&] { return sm->smooth(problem, raw, trajs, stats, deadline); });
  } else {
    auto* rs = static_cast<ConflictResolver*>(s.plugin.get());
    st = guarded(s.id, s.type, [&] { return rs->resolve(problem, raw, trajs, stats, deadline); });
  }
  if (st.ok())
    if (std::string why = check_endpoints(problem.grid, problem.query, trajs, raw.reached_goals); !why.empty())
      st = Status{Code::PluginError, why, s.id};
  return st;
}

}  // namespace taut
