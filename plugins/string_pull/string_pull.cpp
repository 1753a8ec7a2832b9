#include "string_pull.hpp"

#include <chrono>
#include <optional>
#include <string>

#include "interaction_index.hpp"
#include "taut/core/any_angle_bound.hpp"
#include "taut/core/moves.hpp"
#include "taut/core/validator.hpp"
#include "taut/plugin/descriptor.hpp"

namespace taut::string_pull {

namespace {

double ms_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

Status deadline_status(const Deadline& deadline, const std::string& what) {
  return Status::error(deadline.cancelled() ? Code::Cancelled : Code::Timeout,
                       "deadline passed while " + what);
}

// Why the raw plan cannot be smoothed for this query, or "".
std::string check_raw(const Grid& grid, const Query& query, const DiscretePlan& raw) {
  if (raw.configs.empty()) return "the raw plan has no configurations";
  for (std::size_t k = 0; k < raw.configs.size(); ++k) {
    const Configuration& c = raw.configs[k];
    if (c.size() != query.size())
      return "raw configuration " + std::to_string(k) + " has " + std::to_string(c.size()) +
             " agents, the query " + std::to_string(query.size());
    for (std::size_t i = 0; i < c.size(); ++i) {
      if (!grid.free(c[i]))
        return "agent " + std::to_string(i) + " is on a blocked or missing cell at step " + std::to_string(k);
      if (k > 0 && !adjacent_or_same(grid, raw.configs[k - 1][i], c[i], 8))
        return "agent " + std::to_string(i) + " makes an illegal move into step " + std::to_string(k);
    }
  }
  return {};
}

double raw_length(const Grid& grid, const DiscretePlan& raw, std::size_t agent) {
  double sum = 0.0;
  for (int k = 1; k <= raw.steps(); ++k)
    sum += (cell_centre(grid, raw.configs[k][agent]) - cell_centre(grid, raw.configs[k - 1][agent])).norm();
  return sum;
}

}  // namespace

Status StringPullSmoother::configure(const Params& params) {
  options_.critical_regions = params.get_bool("critical_regions", options_.critical_regions);
  const std::int64_t hops = params.get_int("interaction_hops", options_.interaction_hops);
  if (hops < 1 || hops >= InteractionIndex::kNearCap)
    params.fail("interaction_hops", "must be in [1, " + std::to_string(InteractionIndex::kNearCap - 1) +
                                        "], not " + std::to_string(hops));
  const std::int64_t region = params.get_int("region_hops", options_.region_hops);
  if (region < 0 || region > 4) params.fail("region_hops", "must be in [0, 4], not " + std::to_string(region));
  options_.interaction_hops = static_cast<int>(hops);
  options_.region_hops = static_cast<int>(region);
  const std::string rule = params.get_string(
      "pull", options_.rule == PullRule::Farthest ? "farthest" : "first_failure");
  if (rule != "first_failure" && rule != "farthest")
    params.fail("pull", "must be \"first_failure\" or \"farthest\", not \"" + rule + "\"");
  options_.rule = rule == "farthest" ? PullRule::Farthest : PullRule::FirstFailure;
  options_.lower_bound = params.get_bool("lower_bound", options_.lower_bound);
  options_.count_intersections = params.get_bool("count_intersections", options_.count_intersections);
  options_.exact = params.get_bool("exact", options_.exact);
  if (options_.exact) read_exact_options(params, options_.exact_options);
  return Status::success();
}

Status StringPullSmoother::smooth(const Problem& problem, const DiscretePlan& raw,
                                  std::vector<Trajectory>& trajectories, Stats& stats,
                                  const Deadline& deadline) {
  const Grid& grid = problem.grid;
  const Query& query = problem.query;
  if (std::string why = check_raw(grid, query, raw); !why.empty())
    return Status::error(Code::InputError, "string_pull: " + why);

  const auto t0 = std::chrono::steady_clock::now();
  if (options_.exact) {
    if (Status st = smooth_exact(problem, raw, options_, trajectories, stats, deadline); !st.ok()) return st;
    stats["smooth_ms"] = ms_since(t0);
    add_stats(problem, raw, trajectories, stats);
    return Status::success();
  }
  std::optional<InteractionIndex> index;
  if (options_.critical_regions) index.emplace(grid, raw, options_.interaction_hops, options_.region_hops);
  const StringPuller puller(grid, raw, index ? &*index : nullptr, options_.rule);

  std::vector<Trajectory> out(query.size());
  double critical = 0.0;
  for (std::size_t i = 0; i < query.size(); ++i) {
    if (i % 32 == 0 && deadline.expired()) return deadline_status(deadline, "pulling strings");
    const int agent = static_cast<int>(i);
    if (index)
      for (char c : puller.critical_steps(agent)) critical += c;
    out[i] = puller.trajectory(agent, puller.pull(agent, query.agents[i].radius), query.start_time);
  }
  trajectories = std::move(out);
  stats["smooth_ms"] = ms_since(t0);
  // Waypoints kept because their agent interacts (first and last included).
  if (index) stats["critical_waypoints"] = critical;
  add_stats(problem, raw, trajectories, stats);
  return Status::success();
}

void StringPullSmoother::add_stats(const Problem& problem, const DiscretePlan& raw,
                                   const std::vector<Trajectory>& trajectories, Stats& stats) const {
  const Grid& grid = problem.grid;
  const Query& query = problem.query;
  double before = 0.0, after = 0.0;
  for (std::size_t i = 0; i < query.size(); ++i) {
    before += raw_length(grid, raw, i);
    after += trajectories[i].length();
  }
  stats["raw_length"] = before;
  stats["length"] = after;
  stats["reduction"] = before > 0.0 ? (before - after) / before : 0.0;

  if (options_.count_intersections) {
    const auto t1 = std::chrono::steady_clock::now();
    std::vector<double> radii;
    radii.reserve(query.size());
    for (const Agent& a : query.agents) radii.push_back(a.radius);
    ValidatorOptions vo;
    vo.check_obstacles = false;
    stats["intersections_introduced"] = double(validate(grid, trajectories, radii, vo).conflicts.size());
    stats["intersections_ms"] = ms_since(t1);
  }
  if (options_.lower_bound) {
    const auto t2 = std::chrono::steady_clock::now();
    const double lb = AnyAngleBound(grid).sum(query);
    stats["lower_bound"] = lb;
    stats["length_over_lower_bound"] = lb > 0.0 ? after / lb : 1.0;
    stats["lower_bound_ms"] = ms_since(t2);
  }
  log().debug("pulled {} agents: length {:.1f} -> {:.1f}", query.size(), before, after);
}

}  // namespace taut::string_pull

TAUT_REGISTER_PLUGIN(taut::string_pull::StringPullSmoother, "string_pull",
                     "safety-aware string pulling of the grid plan into any-angle trajectories")
