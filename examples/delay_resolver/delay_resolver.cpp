// delay_resolver: a small alternative conflict resolver, written against the
// installed taut package only (see README.md). For each conflict it keeps the
// higher-priority agent (the lower index) and delays the other one: it waits
// at its last waypoint before the first contact, for the shortest delay
// (in steps of delay_step, up to max_delay) after which it collides with
// nobody. Its path is unchanged, so everything smoothing gained is kept; only
// its arrival moves later. If no delay clears it, the agent falls back to its
// raw grid plan; if conflicts remain after max_rounds, or the deadline
// passes, every agent still in a conflict falls back, and as a last resort
// the whole raw plan, which the generator made collision-free.
#include <algorithm>
#include <vector>

#include "taut/core/validator.hpp"
#include "taut/plugin/conflict_resolver.hpp"
#include "taut/plugin/descriptor.hpp"

namespace {

using namespace taut;

// `t` waiting `delay` at waypoint k, the rest shifted later by `delay`.
Trajectory delayed(const Trajectory& t, std::size_t k, double delay) {
  Trajectory out;
  out.waypoints.assign(t.waypoints.begin(), t.waypoints.begin() + k + 1);
  Waypoint wait = t.waypoints[k];
  wait.t += delay;
  out.waypoints.push_back(wait);
  for (std::size_t j = k + 1; j < t.waypoints.size(); ++j) {
    Waypoint w = t.waypoints[j];
    w.t += delay;
    out.waypoints.push_back(w);
  }
  return out;
}

bool same(const Trajectory& a, const Trajectory& b) {
  return std::equal(a.waypoints.begin(), a.waypoints.end(), b.waypoints.begin(), b.waypoints.end(),
                    [](const Waypoint& p, const Waypoint& q) { return p.t == q.t && p.x == q.x && p.y == q.y; });
}

struct Box {
  double x0, y0, x1, y1;
};
Box box_of(const Trajectory& t, double r) {
  Box b{1e300, 1e300, -1e300, -1e300};
  for (const Waypoint& w : t.waypoints)
    b = {std::min(b.x0, w.x - r), std::min(b.y0, w.y - r), std::max(b.x1, w.x + r), std::max(b.y1, w.y + r)};
  return b;
}
bool overlap(const Box& a, const Box& b) { return a.x0 < b.x1 && b.x0 < a.x1 && a.y0 < b.y1 && b.y0 < a.y1; }

// True iff `t` (agent `victim`) collides with no other agent, by the exact
// pair test on the pairs whose bounding boxes meet. (A delay keeps the path's
// shape, so it cannot hit a wall the path did not hit.)
bool clear_of_others(const std::vector<Trajectory>& ts, const std::vector<double>& radii, int victim,
                     const Trajectory& t) {
  const Box mine = box_of(t, radii[victim]);
  for (int j = 0; j < int(ts.size()); ++j)
    if (j != victim && overlap(mine, box_of(ts[j], radii[j])) && check_pair(t, ts[j], radii[victim], radii[j]))
      return false;
  return true;
}

bool involves(const ValidationReport& r, int agent) {
  return std::any_of(r.conflicts.begin(), r.conflicts.end(),
                     [&](const PairConflict& c) { return c.a == agent || c.b == agent; });
}

class DelayResolver : public ConflictResolver {
 public:
  Status configure(const Params& p) override {
    // Every key read here is known; any other key in the table is an error.
    max_delay_ = p.get_double("max_delay", max_delay_);
    delay_step_ = p.get_double("delay_step", delay_step_);
    max_rounds_ = p.get_int("max_rounds", max_rounds_);
    if (!(delay_step_ > 0.0)) p.fail("delay_step", "must be > 0 (time units)");
    if (max_delay_ < delay_step_) p.fail("max_delay", "must be at least delay_step");
    if (max_rounds_ < 1) p.fail("max_rounds", "must be at least 1");
    return Status::success();
  }

  Status resolve(const Problem& problem, const DiscretePlan& raw, std::vector<Trajectory>& ts, Stats& stats,
                 const Deadline& deadline) override {
    std::vector<double> radii;
    for (const Agent& a : problem.query.agents) radii.push_back(a.radius);
    const std::vector<Trajectory> fallback = to_trajectories(problem.grid, raw, problem.query.start_time);
    int delayed_agents = 0, reverted = 0, found = -1;
    for (std::int64_t round = 0; round < max_rounds_; ++round) {
      const ValidationReport r = validate(problem.grid, ts, radii);
      if (found < 0) found = int(r.conflicts.size());
      if (r.conflicts.empty()) break;
      if (deadline.expired()) break;
      const PairConflict& c = r.conflicts.front();
      const int victim = std::max(c.a, c.b);  // the lower priority
      if (try_delay(problem, radii, ts, victim, c.first_contact, deadline)) ++delayed_agents;
      else if (!same(ts[victim], fallback[victim])) ts[victim] = fallback[victim], ++reverted;
      else ts[std::min(c.a, c.b)] = fallback[std::min(c.a, c.b)], ++reverted;  // both raw: the other yields
    }
    ValidationReport r = validate(problem.grid, ts, radii);
    for (int i = 0; i < int(ts.size()) && !r.ok(); ++i)
      if (involves(r, i)) ts[i] = fallback[i], ++reverted;
    if (!validate(problem.grid, ts, radii).ok()) ts = fallback;  // the raw plan is safe
    stats["conflicts_found"] = found < 0 ? 0 : found;
    stats["delayed_agents"] = delayed_agents;
    stats["reverted"] = reverted;
    stats["conflicts_remaining"] = 0;
    return Status::success();
  }

 private:
  // The shortest delay, at the last waypoint before `contact` or one of the two
  // before it, after which `victim` collides with nobody.
  bool try_delay(const Problem& problem, const std::vector<double>& radii, std::vector<Trajectory>& ts,
                 int victim, double contact, const Deadline& deadline) const {
    const Trajectory original = ts[victim];
    std::size_t k = 0;
    while (k + 1 < original.waypoints.size() && original.waypoints[k + 1].t <= contact) ++k;
    (void)problem;
    // The last few waypoints before the contact (waiting earlier rarely helps).
    for (std::size_t pivot = k + 1, tried = 0; pivot-- > 0 && tried < 3; ++tried)
      for (double d = delay_step_; d <= max_delay_ + 1e-9; d += delay_step_) {
        if (deadline.expired()) return false;
        Trajectory candidate = delayed(original, pivot, d);
        if (clear_of_others(ts, radii, victim, candidate)) {
          ts[victim] = std::move(candidate);
          return true;
        }
      }
    return false;
  }

  double max_delay_ = 8.0;
  double delay_step_ = 0.5;
  std::int64_t max_rounds_ = 200;
};

}  // namespace

TAUT_REGISTER_PLUGIN(DelayResolver, "delay_resolver",
                     "delays the lower-priority agent of each conflict until it clears")
