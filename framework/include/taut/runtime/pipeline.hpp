#pragma once
// A pipeline: an ordered chain of plugin instances read from a TOML file.
//
//   [pipeline]
//   stages = ["graph", "generator", "smoother", "resolver"]   # instance ids
//   radius = 0.35          # default agent radius (the CLI may override)
//   time_limit = 60.0      # seconds for the whole run (set_time_limit overrides)
//   log_level = "warn"
//   plugin_path = []       # extra plugin folders, relative to the file
//   one_way_corridors = false  # one-way lanes (taut/core/lanes.hpp) for every stage
//   lane_rows = 1          # rows per band of the lanes; 0: corridor by corridor
//   lane_columns = 1       # columns per band, likewise
//
//   [generator]            # one table per instance: type plus its keys
//   type = "pibt8"
//   ...
//
// Stage kinds must come in the order graph? generator smoother* resolver*.
// Stages run in order; the first failure stops the run and names the stage.
// The validator runs last and a plan that fails it is never reported solved.
// The lanes are the problem's: every stage sees them in query.lanes, and the
// validator counts a move against a lane as a violation.
//
// One deadline per run: deadline() starts it from time_limit (the TOML's, or
// set_time_limit's, which wins in both directions); build_graph and run take
// it as it is and stop with Timeout (or Cancelled when its flag is raised)
// once it has passed, checking before every stage, the validator included,
// and inside each; a stage that returns after the deadline counts as late.
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "taut/core/deadline.hpp"
#include "taut/core/plan.hpp"
#include "taut/core/problem.hpp"
#include "taut/core/validator.hpp"
#include "taut/plugin/graph_source.hpp"
#include "taut/runtime/registry.hpp"

namespace taut {

struct StageTiming {
  std::string stage;  // instance id, or "validate"
  double ms = 0.0;
};

struct PipelineResult {
  Status status;      // Ok iff solved
  bool solved = false;  // every agent at its goal and the plan validated
  // Every stage ran and the validator passed the trajectories: only then is
  // the plan usable (solved, or a partial plan when the generator gave up).
  bool validated = false;
  DiscretePlan raw;
  std::vector<Trajectory> trajectories;
  Stats stats;
  ValidationReport validation;
  std::vector<StageTiming> timings;
  double total_ms = 0.0;
};

struct PipelineSettings {
  double radius = 0.35;
  double time_limit = 60.0;
  std::string log_level = "warn";
  Lanes lanes;  // [pipeline] one_way_corridors, lane_rows, lane_columns; none by default
};

class TAUT_API Pipeline {
 public:
  // Parses and configures every stage; throws Error(ConfigError or
  // PluginError) with file:line:col. `registry` must outlive the pipeline.
  static Pipeline from_file(const std::string& path, Registry& registry);
  // Tables named in `foreign_tables` are left to the caller (the lifelong
  // config keeps [runner], [tasks] and [assigner] beside the stages).
  static Pipeline from_string(const std::string& toml, const std::string& source,
                              Registry& registry, const std::vector<std::string>& foreign_tables = {});
  Pipeline(Pipeline&&) noexcept;
  Pipeline& operator=(Pipeline&&) noexcept;
  ~Pipeline();

  const PipelineSettings& settings() const;
  // Replaces the TOML's time_limit (seconds, > 0; infinity for none). Throws
  // Error(UsageError) for anything else, NaN included.
  void set_time_limit(double seconds);
  // The run's deadline: time_limit seconds from now, cancelled early when
  // `cancel` is raised (e.g. by Ctrl-C).
  Deadline deadline(const std::atomic<bool>* cancel = nullptr) const;
  std::vector<std::string> stage_ids() const;
  bool has_graph_stage() const;

  // Runs the graph stage (the built-in MovingAI source when there is none).
  // Throws Error (the stage's code, Timeout or Cancelled) when it fails.
  Grid build_graph(const GraphRequest& request, const Deadline& deadline);
  // Runs generator, smoothers and resolvers on one query, then validates.
  // `deadline` is the whole run's (see deadline()); it is not shortened.
  PipelineResult run(const Grid& grid, const Query& query, const Deadline& deadline);
  // One receding-horizon window (pipeline_window.cpp): the generator plans
  // exactly query.horizon (> 0) steps, the first `commit` (1..horizon) of them are
  // kept and only those are smoothed, repaired and validated. The
  // trajectories start at query.start_time on the starts' cell centres and
  // end on the centres of raw.configs.back() (raw is cut to commit steps);
  // `solved` means the committed window validated. Goals may repeat.
  // `cut`, if given, sees the generator's plan and may shorten the commit
  // (it returns 1..commit), e.g. to replan as soon as a goal changes.
  PipelineResult run_window(const Grid& grid, const Query& query, int commit,
                            const Deadline& deadline,
                            const std::function<int(const DiscretePlan&)>& cut = {});

  // The framework's way in (src/runtime/pipeline_impl.hpp).
  friend struct PipelineAccess;

 private:
  struct Impl;
  explicit Pipeline(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

}  // namespace taut
