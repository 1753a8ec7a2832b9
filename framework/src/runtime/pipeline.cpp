// Runs the stages of a pipeline on one query, times each, and validates the
// result. A plan that fails validation is never reported as solved.
#include "taut/runtime/pipeline.hpp"

#include <chrono>
#include <cmath>
#include <filesystem>
#include <sstream>

#include "pipeline_impl.hpp"
#include "taut/io/input_file.hpp"

namespace taut {

double ms_since(Clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
}

std::string describe_failure(const ValidationReport& v) {
  std::ostringstream os;
  os << "plan failed validation: " << v.conflicts.size() << " colliding pair(s), "
     << v.obstacles.size() << " obstacle hit(s), " << v.malformed.size() << " malformed trajectory(ies)";
  if (!v.lanes.empty()) os << ", " << v.lanes.size() << " move(s) against a one-way lane";
  if (!v.conflicts.empty())
    os << "; first: agents " << v.conflicts.front().a << " and " << v.conflicts.front().b
       << " at t=" << v.conflicts.front().first_contact;
  else if (!v.obstacles.empty())
    os << "; first: agent " << v.obstacles.front().agent << " at t=" << v.obstacles.front().time;
  else if (!v.lanes.empty())
    os << "; first: agent " << v.lanes.front().agent << " at t=" << v.lanes.front().time << " in corridor cell ("
       << v.lanes.front().cell.x << ", " << v.lanes.front().cell.y << ")";
  return os.str();
}

// Starts must stay starts; goals must be reached when the generator said so.
std::string check_endpoints(const Grid& grid, const Query& q, const std::vector<Trajectory>& trajs,
                            bool reached_goals) {
  if (trajs.size() != q.size()) return "stage returned " + std::to_string(trajs.size()) +
                                       " trajectories for " + std::to_string(q.size()) + " agents";
  for (std::size_t i = 0; i < trajs.size(); ++i) {
    if (trajs[i].empty()) return "agent " + std::to_string(i) + " has an empty trajectory";
    if ((trajs[i].waypoints.front().pos() - cell_centre(grid, q.starts[i])).norm() > 1e-9)
      return "agent " + std::to_string(i) + " does not start at its start cell";
    if (reached_goals && (trajs[i].waypoints.back().pos() - cell_centre(grid, q.goals[i])).norm() > 1e-9)
      return "agent " + std::to_string(i) + " does not end at its goal";
    if (q.is_held(i))
      for (const Waypoint& w : trajs[i].waypoints)
        if ((w.pos() - cell_centre(grid, q.starts[i])).norm() > 1e-9)
          return "agent " + std::to_string(i) + " is held in its start cell but moves at t=" + std::to_string(w.t);
  }
  return {};
}

namespace {

// The generator's contract: configs[0] are the starts, one cell per agent per
// step, and reached_goals only if the last configuration is the goals.
std::string check_raw_plan(const Query& q, const DiscretePlan& raw) {
  if (raw.configs.empty()) return "generator returned no configuration";
  for (const Configuration& c : raw.configs)
    if (c.size() != q.size())
      return "generator returned a configuration of " + std::to_string(c.size()) + " cells for " +
             std::to_string(q.size()) + " agents";
  if (raw.configs.front() != q.starts) return "generator's first configuration is not the starts";
  if (raw.reached_goals && raw.configs.back() != q.goals)
    return "generator says every agent reached its goal, but its last configuration is not the goals";
  for (std::size_t i = 0; i < q.size(); ++i)
    if (q.is_held(i))
      for (std::size_t k = 0; k < raw.configs.size(); ++k)
        if (raw.configs[k][i] != q.starts[i])
          return "agent " + std::to_string(i) + " is held in its start cell but the generator moves it at step " +
                 std::to_string(k);
  return {};
}

// Where a stage's stats go: under "<instance id>." when its plugin type backs
// more than one instance of the pipeline (so neither overwrites the other),
// else under their own names (plan file format version 2).
std::string stats_prefix(const std::vector<Stage>& stages, const Stage& s) {
  int same_type = 0;
  for (const Stage& o : stages) same_type += o.type == s.type;
  return same_type > 1 ? s.id + "." : "";
}

// Timeout or Cancelled once the deadline has passed, naming what was next.
Status deadline_status(const Deadline& d, const std::string& stage) {
  Status st = Status::error(d.cancelled() ? Code::Cancelled : Code::Timeout,
                            d.cancelled() ? "cancelled before this stage"
                                          : "time limit reached before this stage");
  st.stage = stage;
  return st;
}

// A stage that stopped at an expired deadline reports Timeout; a raised
// cancel flag makes it Cancelled whatever the plugin said.
Status after_deadline(Status st, const Deadline& d) {
  if (st.code == Code::Timeout && d.cancelled()) st.code = Code::Cancelled;
  return st;
}

// Runs the validator as the last stage: after a deadline check, on the
// query's lanes, stopping at the deadline; late counts as Timeout.
bool validate_stage(const Problem& problem, const Deadline& deadline, PipelineResult& r) {
  const std::string kStage = "validate";
  if (deadline.expired()) {
    r.status = deadline_status(deadline, kStage);
    return false;
  }
  const auto t0 = Clock::now();
  ValidatorOptions options;
  options.lanes = problem.query.lanes;
  options.deadline = deadline;
  Status st = guarded(kStage, "validator", [&] {
    std::vector<double> radii;
    for (const Agent& a : problem.query.agents) radii.push_back(a.radius);
    r.validation = validate(problem.grid, r.trajectories, radii, options);
    return Status::success();
  });
  if (!st.ok() && st.code != Code::Timeout && st.code != Code::Cancelled && st.code != Code::OutOfMemory)
    st.code = Code::InvalidPlan;
  if (st.ok() && deadline.expired()) {
    st = deadline_status(deadline, kStage);
    st.message = deadline.cancelled() ? "cancelled while validating" : "time limit reached while validating";
  }
  r.timings.push_back({kStage, ms_since(t0)});
  if (!st.ok()) {
    r.status = after_deadline(st, deadline);
    return false;
  }
  r.validated = r.validation.ok();
  if (!r.validated) {
    r.status = Status{Code::InvalidPlan, describe_failure(r.validation), kStage};
    return false;
  }
  return true;
}

}  // namespace

Query with_lanes(const Grid& grid, const Query& query, const Lanes& lanes) {
  Query q = query;
  if (!q.lanes.on()) q.lanes = lanes;
  if (q.lanes.needs_fit()) q.lanes.fit(grid);
  return q;
}

bool run_stages(std::vector<Stage>& stages, const Problem& problem, const Deadline& deadline,
                const StageChecks& checks, PipelineResult& r) {
  const Problem& later = checks.later ? *checks.later : problem;
  bool have_trajectories = false;
  for (Stage& s : stages) {
    if (deadline.expired()) {
      r.status = deadline_status(deadline, s.id);
      return false;
    }
    const auto t0 = Clock::now();
    Status st;
    Stats stage_stats;
    if (s.kind == PluginKind::Generator) {
      auto* g = static_cast<ConfigurationGenerator*>(s.plugin.get());
      st = guarded(s.id, s.type, [&] { return g->generate(problem, r.raw, deadline, stage_stats); });
      if (st.ok()) {
        std::string why = check_raw_plan(problem.query, r.raw);
        if (why.empty() && checks.plan) why = checks.plan(r.raw);
        if (!why.empty()) st = Status{Code::PluginError, why, s.id};
      }
    } else {
      if (!have_trajectories) {
        r.trajectories = to_trajectories(problem.grid, r.raw, problem.query.start_time);
        have_trajectories = true;
      }
      st = run_trajectory_stage(s, later, r.raw, r.trajectories, stage_stats, deadline);
      if (st.ok() && checks.trajectories)
        if (std::string why = checks.trajectories(r.trajectories); !why.empty())
          st = Status{Code::PluginError, why, s.id};
    }
    const std::string prefix = stats_prefix(stages, s);
    for (const auto& [key, value] : stage_stats) r.stats[prefix + key] = value;
    r.timings.push_back({s.id, ms_since(t0)});
    if (!st.ok()) {
      r.status = after_deadline(st, deadline);
      return false;
    }
  }
  if (!have_trajectories) r.trajectories = to_trajectories(problem.grid, r.raw, problem.query.start_time);
  return validate_stage(later, deadline, r);
}

Pipeline::Pipeline(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
Pipeline::Pipeline(Pipeline&&) noexcept = default;
Pipeline& Pipeline::operator=(Pipeline&&) noexcept = default;
Pipeline::~Pipeline() = default;

Pipeline Pipeline::from_string(const std::string& toml, const std::string& source, Registry& registry,
                               const std::vector<std::string>& foreign_tables) {
  return Pipeline(build_pipeline(toml, source, registry, foreign_tables));
}

Pipeline Pipeline::from_file(const std::string& path, Registry& registry) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec))
    throw Error(Code::ConfigError, path + ": is a directory, not a pipeline file");
  if (!std::filesystem::exists(path, ec)) throw Error(Code::ConfigError, path + ": no such file");
  return from_string(read_input_file(path, Code::ConfigError), path, registry);
}

const PipelineSettings& Pipeline::settings() const { return impl_->settings; }

void Pipeline::set_time_limit(double seconds) {
  if (!(seconds > 0.0))  // NaN too
    throw Error(Code::UsageError, "time limit must be a positive number of seconds");
  impl_->settings.time_limit = seconds;
}

Deadline Pipeline::deadline(const std::atomic<bool>* cancel) const {
  return Deadline::in_seconds(impl_->settings.time_limit, cancel);
}

std::vector<std::string> Pipeline::stage_ids() const {
  std::vector<std::string> ids{impl_->graph_id};
  for (const auto& s : impl_->stages) ids.push_back(s.id);
  return ids;
}

bool Pipeline::has_graph_stage() const { return impl_->has_graph_stage; }

Grid Pipeline::build_graph(const GraphRequest& request, const Deadline& deadline) {
  Grid grid;
  Status st = deadline.expired() ? deadline_status(deadline, impl_->graph_id)
                                 : guarded(impl_->graph_id, "graph",
                                           [&] { return impl_->graph->build(request, grid, deadline); });
  // A source that finished after the deadline still counts as late.
  if (st.ok() && deadline.expired()) {
    st = deadline_status(deadline, impl_->graph_id);
    st.message = deadline.cancelled() ? "cancelled while building the graph"
                                      : "time limit reached while building the graph";
  }
  st = after_deadline(st, deadline);
  if (!st.ok()) throw Error(st.code, st.describe());
  return grid;
}

PipelineResult Pipeline::run(const Grid& grid, const Query& query, const Deadline& deadline) {
  const auto t_start = Clock::now();
  PipelineResult r;
  auto finish = [&] {
    r.total_ms = ms_since(t_start);
    return r;
  };
  try {
    check_query(grid, query);
  } catch (const Error& e) {
    r.status = Status::error(e.code(), e.what());
    return finish();
  }
  const Query q = with_lanes(grid, query, impl_->settings.lanes);
  const bool validated = run_stages(impl_->stages, Problem{grid, q}, deadline, {}, r);
  // A plan that ran through every stage gets its figures, valid or not.
  if (!validated && !(r.status.code == Code::InvalidPlan && r.status.stage == "validate")) return finish();

  double makespan = 0.0, soc = 0.0, length = 0.0;
  for (const Trajectory& t : r.trajectories) {
    makespan = std::max(makespan, t.end_time() - query.start_time);
    soc += t.end_time() - query.start_time;
    length += t.length();
  }
  r.stats["makespan"] = makespan;
  r.stats["sum_of_costs"] = soc;
  r.stats["length"] = length;

  if (!validated) {
    // r.status says why
  } else if (!r.raw.reached_goals) {
    std::size_t away = 0;
    if (!r.raw.configs.empty())
      for (std::size_t i = 0; i < query.size(); ++i) away += r.raw.configs.back()[i] != query.goals[i];
    r.status = Status::error(Code::NoSolution,
                             "generator stopped after " + std::to_string(r.raw.steps()) + " steps with " +
                                 std::to_string(away) + " agent(s) not at their goals");
    r.status.stage = impl_->stages.empty() ? "" : impl_->stages.front().id;
  } else {
    r.solved = true;
  }
  return finish();
}

}  // namespace taut
