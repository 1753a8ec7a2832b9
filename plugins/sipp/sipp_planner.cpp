#include "sipp_planner.hpp"

#include <algorithm>
#include <cmath>
#include <queue>
#include <tuple>
#include <unordered_map>
#include <unordered_set>
#include <utility>

#include "taut/core/moves.hpp"

namespace taut::sipp {

namespace {
constexpr double kEps = 1e-9;
// Departures are first looked for this soon after arrival.
constexpr double kShortWait = 4.0;
// Accepted moves keep this much more than the validator's tolerance.
constexpr double kVerifySlack = 0.1 * kContactTolerance;

std::uint64_t state_key(CellId c, int interval) {
  return (static_cast<std::uint64_t>(static_cast<std::uint32_t>(c)) << 32) |
         static_cast<std::uint32_t>(interval);
}
}  // namespace

SippPlanner::SippPlanner(const Grid& grid, const MovingObstacles& obstacles, SippOptions options)
    : grid_(grid), obstacles_(obstacles), options_(std::move(options)) {
  if (options_.lanes.needs_fit()) options_.lanes.fit(grid_);
}

std::vector<Interval> SippPlanner::cell_intervals(int agent, double r, CellId c, double from,
                                                  double to) const {
  const Vec2 p = cell_centre(grid_, c);
  const double reach = r + obstacles_.max_radius() + options_.margin;
  obstacles_.collect(agent, p, p, reach, from, to, cell_pieces_);
  return safe_intervals(cell_pieces_, p, r, from, to, options_.margin);
}

const std::vector<Interval>& SippPlanner::intervals_of(CellId c) {
  auto it = cache_.find(c);
  if (it != cache_.end()) return it->second;
  auto v = cell_intervals(query_->agent, query_->radius, c, query_->start_time, horizon_);
  return cache_.emplace(c, std::move(v)).first->second;
}

double SippPlanner::lower_bound_time(CellId a, CellId b) const {
  const int dx = std::abs(grid_.x_of(a) - grid_.x_of(b));
  const int dy = std::abs(grid_.y_of(a) - grid_.y_of(b));
  if (options_.connectivity == 4) return dx + dy;
  const int lo = std::min(dx, dy), hi = std::max(dx, dy);
  return (hi - lo) + lo * options_.diagonal_duration;
}

double SippPlanner::earliest_free(const std::vector<Interval>& bad, double lo, double hi) {
  double t = lo;
  for (const Interval& b : bad) {
    if (b.hi <= t) continue;
    if (b.lo >= t) break;  // t itself is free (intervals are open)
    t = b.hi;
  }
  return t <= hi ? t : kForever;
}

bool SippPlanner::move_is_safe(const Vec2& a, const Vec2& u, double depart, double d) const {
  const double r = query_->radius;
  for (const ObstaclePiece& o : pieces_) {
    const double s = std::max(depart, o.t0), e = std::min(depart + d, o.t1);
    if (!(s <= e)) continue;
    const Vec2 mine = a + u * (s - depart);
    const RelativeMotion m{mine - o.at(s), u - o.v, e - s};
    const double need = r + o.radius + options_.margin - kVerifySlack;
    if (piece_contact(m, need).first_contact) return false;
  }
  return true;
}

SippResult SippPlanner::plan(const SippQuery& query, const Deadline& deadline) {
  SippResult out;
  query_ = &query;
  cache_.clear();
  horizon_ = query.start_time;
  for (const SippGoal& g : query.goals) horizon_ = std::max(horizon_, g.time);
  if (query.goals.empty() || deadline.expired()) return out;
  // A goal whose cell is not safe at the goal time (or, for "stay forever",
  // from some time on) can never be reached: drop it before searching.
  std::vector<char> reachable(query.goals.size(), 0);
  bool any = false;
  for (std::size_t k = 0; k < query.goals.size(); ++k) {
    const SippGoal& g = query.goals[k];
    for (const Interval& iv : intervals_of(g.cell))
      if (g.time == kForever ? iv.hi == kForever : iv.lo <= g.time && iv.hi >= g.time) reachable[k] = 1;
    any = any || reachable[k];
  }
  if (!any) return out;

  const auto& start_iv = intervals_of(query.start);
  int start_interval = -1;
  for (int i = 0; i < static_cast<int>(start_iv.size()); ++i)
    if (start_iv[i].lo <= query.start_time + kEps && start_iv[i].hi >= query.start_time)
      start_interval = i;
  if (start_interval < 0) return out;

  // Goals are in order of preference: once goal k is found, the search goes
  // on only for goals before k.
  int limit = static_cast<int>(query.goals.size());
  // Heuristic: the fastest time to any wanted goal still reachable in time.
  auto heuristic = [&](CellId c, double t) {
    double best = kForever;
    for (int k = 0; k < limit; ++k) {
      if (!reachable[k]) continue;
      const SippGoal& g = query.goals[k];
      const double lb = lower_bound_time(c, g.cell);
      if (t + lb <= g.time + kEps) best = std::min(best, lb);
    }
    return best;
  };

  auto walk_back = [&](const std::vector<Node>& all, int id, double goal_time) {
    std::vector<int> chain;
    for (int v = id; v >= 0; v = all[v].parent) chain.push_back(v);
    std::reverse(chain.begin(), chain.end());
    std::vector<Waypoint> w;
    for (std::size_t i = 0; i < chain.size(); ++i) {
      const Node& m = all[chain[i]];
      const Vec2 p = cell_centre(grid_, m.cell);
      if (i > 0 && m.departure_from_parent > w.back().t + kEps) {
        const Vec2 q = w.back().pos();
        w.push_back({m.departure_from_parent, q.x(), q.y()});
      }
      w.push_back({m.arrival, p.x(), p.y()});
    }
    if (goal_time != kForever) {
      if (goal_time > w.back().t + kEps) {
        w.push_back({goal_time, w.back().x, w.back().y});
      } else if (w.size() > 1) {
        w.back().t = goal_time;  // arrival within kEps of the goal time
      }
    }
    return w;
  };

  std::vector<Node> nodes{{query.start, start_interval, query.start_time, query.start_time, -1}};
  std::unordered_map<std::uint64_t, int> best;
  std::unordered_set<std::uint64_t> closed;
  best[state_key(query.start, start_interval)] = 0;
  using Entry = std::tuple<double, double, int>;  // f, arrival, node
  std::priority_queue<Entry, std::vector<Entry>, std::greater<>> open;
  open.emplace(query.start_time + heuristic(query.start, query.start_time), query.start_time, 0);

  const double reach = query.radius + obstacles_.max_radius() + options_.margin;
  const double longest = std::max(1.0, options_.diagonal_duration);
  int cap = options_.max_expansions;
  std::vector<Interval> bad;
  std::vector<std::pair<Vec2, Vec2>> boxes;  // of the collected pieces
  std::vector<std::pair<int, int>> done;     // (move, target interval) already reached

  while (!open.empty()) {
    const auto [f, g, id] = open.top();
    open.pop();
    const Node n = nodes[id];
    const std::uint64_t key = state_key(n.cell, n.interval);
    if (!closed.insert(key).second) continue;
    if (++out.expansions > cap) break;
    if ((out.expansions & 31) == 0 && deadline.expired()) break;

    const Interval here = intervals_of(n.cell)[n.interval];
    for (int k = 0; k < limit; ++k) {
      const SippGoal& goal = query.goals[k];
      if (goal.cell != n.cell) continue;
      const bool ok = goal.time == kForever ? here.hi == kForever
                                            : n.arrival <= goal.time + kEps && here.hi >= goal.time;
      if (!ok) continue;
      out.found = true;
      out.goal = k;
      out.waypoints = walk_back(nodes, id, goal.time);
      limit = k;
      // Look for a preferred goal for about as long again, no longer.
      cap = std::min(cap, 2 * out.expansions + 64);
      break;
    }
    if (limit == 0) break;
    if (heuristic(n.cell, n.arrival) == kForever) continue;

    // Departures up to the end of the interval, the horizon, or max_wait;
    // first within a short look-ahead (most moves leave soon), then, for the
    // targets still open, over the whole range.
    const double depart_hi = std::min({here.hi, horizon_, n.arrival + options_.max_wait});
    if (depart_hi < n.arrival) continue;
    const Vec2 a = cell_centre(grid_, n.cell);
    const int moves = options_.connectivity == 4 ? 5 : 9;
    done.clear();
    for (double span : {kShortWait, options_.max_wait}) {
      const double hi_now = std::min(depart_hi, n.arrival + span);
      obstacles_.collect(query.agent, a - Vec2(1, 1), a + Vec2(1, 1), reach, n.arrival,
                         hi_now + longest, pieces_);
      boxes.clear();
      for (const ObstaclePiece& o : pieces_) {
        const Vec2 p = o.at(std::max(o.t0, n.arrival)), q = o.at(std::min(o.t1, hi_now + longest));
        boxes.push_back({p.cwiseMin(q), p.cwiseMax(q)});
      }
      for (int mi = 1; mi < moves; ++mi) {
        const Move mv = kMoves[mi];
        const int x = grid_.x_of(n.cell), y = grid_.y_of(n.cell);
        if (!move_allowed(grid_, x, y, mv.dx, mv.dy)) continue;
        if (against_lane(grid_, options_.lanes, x, y, mv.dx, mv.dy)) continue;
        const CellId c2 = grid_.id(x + mv.dx, y + mv.dy);
        if (query.allowed && !(*query.allowed)[c2]) continue;
        const double d = (mv.dx != 0 && mv.dy != 0) ? options_.diagonal_duration : 1.0;
        const Vec2 u = Vec2(mv.dx, mv.dy) / d;
        if (heuristic(c2, n.arrival + d) == kForever) continue;
        const Vec2 b = a + Vec2(mv.dx, mv.dy);
        const Vec2 lo = a.cwiseMin(b), hi = a.cwiseMax(b);
        bad.clear();
        for (std::size_t pi = 0; pi < pieces_.size(); ++pi) {
          const ObstaclePiece& o = pieces_[pi];
          // Boxes farther apart than the radii cannot touch.
          const Vec2 gap = (boxes[pi].first - hi).cwiseMax(lo - boxes[pi].second).cwiseMax(0.0);
          if (gap.norm() >= query.radius + o.radius + options_.margin) continue;
          if (auto bd = bad_departures(a, u, d, query.radius, o, options_.margin)) bad.push_back(*bd);
        }
        merge_intervals(bad);
        const auto& targets = intervals_of(c2);
        for (int j = 0; j < static_cast<int>(targets.size()); ++j) {
          const Interval& J = targets[j];
          if (J.hi < n.arrival + d) continue;
          if (J.lo > hi_now + d) break;
          if (std::find(done.begin(), done.end(), std::pair{mi, j}) != done.end()) continue;
          const double lo_t = std::max(n.arrival, J.lo - d), hi_t = std::min(hi_now, J.hi - d);
          if (lo_t > hi_t) continue;
          const double tau = earliest_free(bad, lo_t, hi_t);
          if (tau == kForever) continue;
          done.emplace_back(mi, j);
          const double arrival = tau + d;
          const double h = heuristic(c2, arrival);
          if (h == kForever) continue;
          const std::uint64_t k2 = state_key(c2, j);
          if (closed.count(k2) != 0) continue;
          auto it = best.find(k2);
          if (it != best.end() && nodes[it->second].arrival <= arrival) continue;
          if (!move_is_safe(a, u, tau, d)) continue;
          nodes.push_back({c2, j, arrival, tau, id});
          best[k2] = static_cast<int>(nodes.size()) - 1;
          open.emplace(arrival + h, arrival, static_cast<int>(nodes.size()) - 1);
        }
      }
      if (hi_now >= depart_hi) break;
    }
  }
  return out;
}

}  // namespace taut::sipp
