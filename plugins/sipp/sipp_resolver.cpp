#include "sipp_resolver.hpp"

#include <chrono>
#include <cmath>
#include <limits>

#include <spdlog/spdlog.h>

#include "taut/plugin/descriptor.hpp"

namespace taut::sipp {

Status SippResolver::configure(const Params& p) {
  // Integers are range-checked on their 64-bit values, then narrowed.
  constexpr std::int64_t kIntMax = std::numeric_limits<int>::max();
  RepairOptions o;
  o.time_budget = p.get_double("time_budget", o.time_budget);
  if (!(o.time_budget >= 0.0)) p.fail("time_budget", "must be >= 0 seconds");
  o.total_time_budget = p.get_double("total_time_budget", o.total_time_budget);
  if (!(o.total_time_budget >= 0.0)) p.fail("total_time_budget", "must be >= 0 seconds");
  o.total_expansions = p.get_int("total_expansions", o.total_expansions);
  if (o.total_expansions < 0) p.fail("total_expansions", "must be >= 0 (0: no limit)");
  o.sipp.max_expansions = static_cast<int>(p.get_int("max_expansions", o.sipp.max_expansions, 1, kIntMax, "must be >= 1"));
  o.sipp.connectivity = static_cast<int>(p.get_int("connectivity", o.sipp.connectivity, 4, 8, "must be 4 or 8"));
  if (o.sipp.connectivity != 4 && o.sipp.connectivity != 8) p.fail("connectivity", "must be 4 or 8");
  o.sipp.diagonal_duration = p.get_double("diagonal_duration", o.sipp.diagonal_duration);
  if (!(o.sipp.diagonal_duration >= 1.0 && o.sipp.diagonal_duration <= std::sqrt(2.0) + 1e-12))
    p.fail("diagonal_duration", "must be in [1, sqrt(2)] (1 = as fast as the grid plan)");
  o.sipp.margin = p.get_double("margin", o.sipp.margin);
  if (!(o.sipp.margin >= 0.0 && o.sipp.margin < 1.0)) p.fail("margin", "must be in [0, 1) cells");
  o.sipp.max_wait = p.get_double("max_wait", o.sipp.max_wait);
  if (!(o.sipp.max_wait > 0.0)) p.fail("max_wait", "must be > 0");
  o.rejoin_window = p.get_double("rejoin_window", o.rejoin_window);
  if (!(o.rejoin_window > 0.0)) p.fail("rejoin_window", "must be > 0");
  o.max_rejoins = static_cast<int>(p.get_int("max_rejoins", o.max_rejoins, 1, kIntMax, "must be >= 1"));
  o.start_anchors = static_cast<int>(p.get_int("start_anchors", o.start_anchors, 1, kIntMax, "must be >= 1"));
  o.max_pair_attempts =
      static_cast<int>(p.get_int("max_pair_attempts", o.max_pair_attempts, 0, kIntMax, "must be >= 0"));
  o.try_both = p.get_bool("try_both", o.try_both);
  o.corridor = static_cast<int>(p.get_int("corridor", o.corridor, 0, kIntMax, "must be >= 0 cells (0: no limit)"));
  options_ = o;
  return Status::success();
}

Status SippResolver::resolve(const Problem& problem, const DiscretePlan& raw,
                             std::vector<Trajectory>& trajectories, Stats& stats,
                             const Deadline& deadline) {
  const auto t_start = std::chrono::steady_clock::now();
  RepairStats rs;
  ConflictRepair repair(problem, raw, trajectories, options_, deadline);
  const Status st = repair.run(rs);
  const double ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t_start).count();
  stats["conflicts_found"] = rs.conflicts_found;
  stats["resolved_by_sipp"] = rs.resolved_by_sipp;
  stats["reverted"] = rs.reverted;
  stats["conflicts_remaining"] = rs.conflicts_remaining;
  stats["obstacle_reverts"] = rs.obstacle_agents;
  stats["sipp_searches"] = rs.sipp_searches;
  stats["sipp_search_ms"] = rs.sipp_search_ms;
  stats["sipp_validations"] = rs.validations;
  stats["sipp_ms"] = ms;
  log().debug("{} conflict(s): {} fixed by SIPP, {} reverted, {} left; {:.1f} ms", rs.conflicts_found,
              rs.resolved_by_sipp, rs.reverted, rs.conflicts_remaining, ms);
  return st;
}

}  // namespace taut::sipp

TAUT_REGISTER_PLUGIN(taut::sipp::SippResolver, "sipp",
                     "repairs smoothing conflicts with continuous-time SIPP, falling back to the raw plan")
