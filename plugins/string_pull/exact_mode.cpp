#include "exact_mode.hpp"

#include <optional>
#include <set>

#include "interaction_index.hpp"
#include "string_pull.hpp"
#include "taut/core/validator.hpp"

namespace taut::string_pull {

namespace {

// Puts every agent that collides or hits the map back on its raw trajectory
// until the set validates (the raw plan does); returns how many were put back.
int fall_back_until_valid(const Grid& grid, std::vector<Trajectory>& current, const std::vector<Trajectory>& raw,
                          const std::vector<double>& radii) {
  std::set<int> back;
  for (;;) {
    const ValidationReport v = validate(grid, current, radii);
    std::set<int> bad(v.malformed.begin(), v.malformed.end());
    for (const PairConflict& c : v.conflicts) bad.insert({c.a, c.b});
    for (const ObstacleViolation& o : v.obstacles) bad.insert(o.agent);
    std::erase_if(bad, [&](int i) { return back.count(i) > 0; });
    if (bad.empty()) return static_cast<int>(back.size());
    for (int i : bad) current[i] = raw[i];
    back.insert(bad.begin(), bad.end());
  }
}

// Drops trailing waypoints at the final position, so the last waypoint is the
// arrival at the goal.
void trim_final_wait(Trajectory& t) {
  auto& w = t.waypoints;
  while (w.size() >= 2 && w[w.size() - 2].pos() == w.back().pos()) w.pop_back();
}

// The paper's critical waypoints as times, per agent (the frozen ablation).
std::vector<std::vector<double>> critical_times(const Grid& grid, const DiscretePlan& raw,
                                                const StringPullOptions& o, double t0) {
  const InteractionIndex index(grid, raw, o.interaction_hops, o.region_hops);
  const StringPuller puller(grid, raw, &index, o.rule);
  std::vector<std::vector<double>> frozen(raw.agents());
  for (std::size_t i = 0; i < frozen.size(); ++i) {
    const std::vector<char> c = puller.critical_steps(static_cast<int>(i));
    for (std::size_t s = 0; s < c.size(); ++s)
      if (c[s]) frozen[i].push_back(t0 + static_cast<double>(s));
  }
  return frozen;
}

}  // namespace

void read_exact_options(const Params& params, ExactModeOptions& options) {
  const std::string start = params.get_string(
      "start", options.start == ExactStart::Raw ? "raw" : options.start == ExactStart::Input ? "input" : "safety_aware");
  if (start != "raw" && start != "safety_aware" && start != "input")
    params.fail("start", "must be \"raw\", \"safety_aware\" or \"input\", not \"" + start + "\"");
  options.start = start == "raw" ? ExactStart::Raw : start == "input" ? ExactStart::Input : ExactStart::SafetyAware;
  options.through_critical = params.get_bool("through_critical", options.through_critical);
  ExactPullOptions& p = options.pull;
  const std::int64_t passes = params.get_int("max_passes", p.max_passes);
  if (passes < 1 || passes > 1000) params.fail("max_passes", "must be in [1, 1000]");
  p.max_passes = static_cast<int>(passes);
  p.max_candidates = params.get_int("max_candidates", p.max_candidates);
  if (p.max_candidates < 0) params.fail("max_candidates", "must be >= 0 (0: no limit)");
  p.time_budget = params.get_double("time_budget", p.time_budget);
  if (!(p.time_budget >= 0.0)) params.fail("time_budget", "must be >= 0 seconds (0: none)");
  p.retime = params.get_bool("retime", p.retime);
  p.retime_speed = params.get_double("retime_speed", p.retime_speed);
  if (!(p.retime_speed > 0.0 && p.retime_speed <= kTopSpeed))
    params.fail("retime_speed", "must be in (0, sqrt(2)]");
  const std::string search = params.get_string("search", p.search == EndSearch::Gallop ? "gallop" : "extend");
  if (search != "gallop" && search != "extend")
    params.fail("search", "must be \"gallop\" or \"extend\", not \"" + search + "\"");
  p.search = search == "gallop" ? EndSearch::Gallop : EndSearch::Extend;
  const std::int64_t look = params.get_int("lookahead", p.lookahead);
  if (look < 0 || look > 1000) params.fail("lookahead", "must be in [0, 1000]");
  p.lookahead = static_cast<int>(look);
  const std::string order = params.get_string("order", p.order == PassOrder::Gain ? "gain" : "index");
  if (order != "gain" && order != "index") params.fail("order", "must be \"gain\" or \"index\", not \"" + order + "\"");
  p.order = order == "gain" ? PassOrder::Gain : PassOrder::Index;
  p.corner_cuts = params.get_bool("corner_cuts", p.corner_cuts);
  p.debug_check = params.get_bool("debug_check", p.debug_check);
}

Status smooth_exact(const Problem& problem, const DiscretePlan& raw, const StringPullOptions& options,
                    std::vector<Trajectory>& trajectories, Stats& stats, const Deadline& deadline) {
  const Grid& grid = problem.grid;
  const Query& query = problem.query;
  const ExactModeOptions& mode = options.exact_options;
  const double t0 = query.start_time;
  std::vector<double> radii;
  for (const Agent& a : query.agents) radii.push_back(a.radius);
  const std::vector<Trajectory> base = to_trajectories(grid, raw, t0);

  std::vector<Trajectory> current;
  if (mode.start == ExactStart::Raw) {
    current = base;
  } else if (mode.start == ExactStart::Input) {
    if (trajectories.size() != query.size())
      return Status::error(Code::InputError, "string_pull: " + std::to_string(trajectories.size()) +
                                                 " incoming trajectories for " + std::to_string(query.size()) +
                                                 " agents");
    current = trajectories;
    for (Trajectory& t : current) trim_final_wait(t);
  } else {
    std::optional<InteractionIndex> index;
    if (options.critical_regions) index.emplace(grid, raw, options.interaction_hops, options.region_hops);
    const StringPuller puller(grid, raw, index ? &*index : nullptr, options.rule);
    current.resize(query.size());
    for (std::size_t i = 0; i < query.size(); ++i)
      current[i] = puller.trajectory(int(i), puller.pull(int(i), radii[i]), t0);
  }
  if (mode.start != ExactStart::Raw) stats["start_fallbacks"] = fall_back_until_valid(grid, current, base, radii);

  std::vector<std::vector<double>> frozen;
  if (!mode.through_critical) frozen = critical_times(grid, raw, options, t0);
  ExactPullOptions pull = mode.pull;
  pull.seed = query.seed;
  ExactPuller puller(grid, current, radii, frozen, pull, t0);
  const ExactPullReport report = puller.run(deadline);
  if (report.debug_failed)
    return Status::error(Code::InternalError, "string_pull: an accepted shortcut failed the brute-force check");
  if (deadline.expired())
    return Status::error(deadline.cancelled() ? Code::Cancelled : Code::Timeout,
                         "deadline passed while pulling strings exactly");
  trajectories = std::move(current);
  stats["passes"] = report.passes;
  stats["shortcuts_tried"] = double(report.tried);
  stats["shortcuts_accepted"] = double(report.accepted);
  stats["pairs_tested"] = double(report.pairs_tested);
  stats["budget_hit"] = report.budget_hit ? 1.0 : 0.0;
  return Status::success();
}

}  // namespace taut::string_pull
