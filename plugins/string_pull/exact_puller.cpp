#include "exact_puller.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <span>

#include "taut/core/validator.hpp"

namespace taut::string_pull {

namespace {

constexpr double kGainEps = 1e-9;
constexpr double kMinCutPiece = 0.05;  // corners between shorter pieces are left alone
constexpr double kMinCutGain = 1e-4;   // nor cut for less

std::uint64_t mix(std::uint64_t x) {  // splitmix64 finaliser
  x += 0x9e3779b97f4a7c15ull;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ull;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebull;
  return x ^ (x >> 31);
}

}  // namespace

ExactPuller::ExactPuller(const Grid& grid, std::vector<Trajectory>& trajectories,
                         const std::vector<double>& radii, const std::vector<std::vector<double>>& frozen,
                         const ExactPullOptions& options, double t0)
    : grid_(grid),
      trajectories_(trajectories),
      radii_(radii),
      frozen_(frozen),
      options_(options),
      check_(grid, trajectories, radii, t0) {}

bool ExactPuller::out_of_budget(const Deadline& deadline) {
  if (report_.budget_hit) return true;
  if (options_.max_candidates > 0 && report_.tried >= options_.max_candidates) report_.budget_hit = true;
  if (report_.tried % 32 == 0 && (budget_.expired() || deadline.expired())) report_.budget_hit = true;
  return report_.budget_hit;
}

bool frozen_between(const std::vector<double>& f, double from, double to) {
  auto it = std::upper_bound(f.begin(), f.end(), from + kGainEps);
  return it != f.end() && *it < to - kGainEps;
}

int farthest_end(const std::vector<Waypoint>& w, int a, const std::vector<double>& frozen) {
  int lo = a + 2, hi = static_cast<int>(w.size());  // the first b that holds a frozen time, or w.size()
  while (lo < hi) {
    const int mid = lo + (hi - lo) / 2;
    if (frozen_between(frozen, w[a].t, w[mid].t)) hi = mid;
    else lo = mid + 1;
  }
  return std::min(lo, static_cast<int>(w.size())) - 1;
}

bool ExactPuller::frozen_inside(int agent, double from, double to) const {
  return !frozen_.empty() && frozen_between(frozen_[agent], from, to);
}

std::vector<int> ExactPuller::pass_order() const {
  const int n = static_cast<int>(trajectories_.size());
  std::vector<int> order(n);
  std::iota(order.begin(), order.end(), 0);
  if (options_.order == PassOrder::Index) return order;
  std::vector<double> gain(n);
  std::vector<std::uint64_t> tie(n);
  for (int i = 0; i < n; ++i) {
    const Trajectory& t = trajectories_[i];
    gain[i] = t.empty() ? 0.0 : t.length() - (t.waypoints.back().pos() - t.waypoints.front().pos()).norm();
    tie[i] = mix(options_.seed ^ mix(static_cast<std::uint64_t>(i)));
  }
  std::sort(order.begin(), order.end(), [&](int x, int y) {
    return gain[x] != gain[y] ? gain[x] > gain[y] : tie[x] < tie[y];
  });
  return order;
}

std::vector<Waypoint> ExactPuller::try_shortcut(int agent, const std::vector<Waypoint>& w, int a, int b) {
  ++report_.tried;
  static constexpr Timing kAll[] = {Timing::Follow, Timing::Uniform, Timing::Early, Timing::Late};
  static constexpr Timing kPaper[] = {Timing::Uniform};
  const auto timings = options_.retime ? std::span<const Timing>(kAll) : std::span<const Timing>(kPaper);
  for (Timing timing : timings) {
    std::vector<Waypoint> s = straight_stretch(w, a, b, timing, options_.retime_speed);
    if (!s.empty() && check_.clear(agent, s)) return s;
  }
  return {};
}

double ExactPuller::sweep(int agent, const Deadline& deadline) {
  const std::vector<Waypoint>& w = trajectories_[agent].waypoints;
  const int n = static_cast<int>(w.size()) - 1;
  if (n < 2) return 0.0;
  const double r = radii_[agent];
  std::vector<Waypoint> out{w[0]};
  std::vector<Waypoint> best_stretch;
  double saved = 0.0;
  for (int a = 0; a < n;) {
    int best = -1;
    bool changed = false;
    // Tests shortcut a -> b; on success it becomes the best so far.
    auto test = [&](int b) {
      if (stretch_length(w, a, b) - (w[b].pos() - w[a].pos()).norm() <= kGainEps) {
        best = b;  // already straight: nothing to test, nothing to gain
        changed = false;
        return true;
      }
      if (!segment_clear(grid_, w[a].pos(), w[b].pos(), r)) return false;
      std::vector<Waypoint> s = try_shortcut(agent, w, a, b);
      if (s.empty()) return false;
      best = b;
      changed = true;
      best_stretch = std::move(s);
      return true;
    };
    // The farthest end the frozen waypoints allow.
    const int limit = frozen_.empty() ? n : farthest_end(w, a, frozen_[agent]);
    if (options_.search == EndSearch::Extend) {
      int refusals = 0;
      for (int b = a + 2; b <= limit && !out_of_budget(deadline); ++b) {
        if (test(b)) {
          refusals = 0;
        } else if (!segment_clear(grid_, w[a].pos(), w[b].pos(), r) || ++refusals > options_.lookahead) {
          break;
        }
      }
    } else {
      // Galloping: a + 2, a + 3, a + 5, a + 9, ... up to the first failure,
      // then bisection between the last success and that failure.
      int ok = a + 1, fail = limit + 1;
      for (int step = 1; a + 1 + step <= limit && !out_of_budget(deadline); step *= 2) {
        const int b = a + 1 + step;
        if (!test(b)) {
          fail = b;
          break;
        }
        ok = b;
      }
      if (fail > limit && ok < limit && !out_of_budget(deadline)) {
        if (test(limit)) ok = limit; else fail = limit;
      }
      while (fail - ok > 1 && !out_of_budget(deadline)) {
        const int mid = ok + (fail - ok) / 2;
        (test(mid) ? ok : fail) = mid;
      }
    }
    if (best < 0 || !changed) {
      const int to = best < 0 ? a + 1 : best;
      out.insert(out.end(), w.begin() + a + 1, w.begin() + to + 1);
      a = to;
      continue;
    }
    saved += stretch_length(w, a, best) - stretch_length(best_stretch, 0, int(best_stretch.size()) - 1);
    out.insert(out.end(), best_stretch.begin() + 1, best_stretch.end());
    ++report_.accepted;
    a = best;
  }
  if (options_.corner_cuts && !out_of_budget(deadline)) saved += cut_corners(agent, out);
  if (saved <= 0.0) return 0.0;
  // Only the changed span is entered again (the ends never change).
  auto same = [](const Waypoint& p, const Waypoint& q) { return p.t == q.t && p.x == q.x && p.y == q.y; };
  const std::size_t m = std::min(w.size(), out.size());
  std::size_t head = 0, tail = 0;
  while (head + 1 < m && same(w[head + 1], out[head + 1])) ++head;
  while (tail + 1 < m - head && same(w[w.size() - 2 - tail], out[out.size() - 2 - tail])) ++tail;
  const double from = w[head].t, to = w[w.size() - 1 - tail].t;
  trajectories_[agent].waypoints = std::move(out);
  check_.committed(agent, from, to);
  if (options_.debug_check && !brute_force_ok(agent)) report_.debug_failed = true;
  return saved;
}

double ExactPuller::cut_corners(int agent, std::vector<Waypoint>& w) {
  if (w.size() < 3) return 0.0;
  const double r = radii_[agent];
  std::vector<Waypoint> out{w.front()};
  double saved = 0.0;
  for (std::size_t k = 1; k + 1 < w.size(); ++k) {
    const Waypoint& p = out.back();  // the previous corner may have been cut already
    const Waypoint& c = w[k];
    const Waypoint& n = w[k + 1];
    const double l1 = (c.pos() - p.pos()).norm(), l2 = (n.pos() - c.pos()).norm();
    bool cut = false;
    if (l1 >= kMinCutPiece && l2 >= kMinCutPiece && !frozen_inside(agent, p.t, n.t)) {
      for (double f : {0.5, 0.25}) {
        const double f1 = std::min(f, f * l2 / l1), f2 = std::min(f, f * l1 / l2);  // equal legs
        const Waypoint a{c.t + f1 * (p.t - c.t), c.x + f1 * (p.x - c.x), c.y + f1 * (p.y - c.y)};
        const Waypoint b{c.t + f2 * (n.t - c.t), c.x + f2 * (n.x - c.x), c.y + f2 * (n.y - c.y)};
        const double gain = (a.pos() - c.pos()).norm() + (b.pos() - c.pos()).norm() - (b.pos() - a.pos()).norm();
        if (gain < kMinCutGain) break;
        if (!segment_clear(grid_, a.pos(), b.pos(), r)) continue;
        ++report_.tried;
        if (!check_.clear(agent, {a, b})) continue;
        ++report_.accepted;
        out.push_back(a);
        out.push_back(b);
        saved += gain;
        cut = true;
        break;
      }
    }
    if (!cut) out.push_back(c);
  }
  out.push_back(w.back());
  w = std::move(out);
  return saved;
}

bool ExactPuller::brute_force_ok(int agent) const {
  const Trajectory& t = trajectories_[agent];
  if (t.max_speed() > kTopSpeed + 1e-9) return false;
  for (std::size_t k = 1; k < t.waypoints.size(); ++k) {
    if (!(t.waypoints[k].t > t.waypoints[k - 1].t)) return false;
    if (!segment_clear(grid_, t.waypoints[k - 1].pos(), t.waypoints[k].pos(), radii_[agent])) return false;
  }
  for (std::size_t j = 0; j < trajectories_.size(); ++j)
    if (int(j) != agent && check_pair(t, trajectories_[j], radii_[agent], radii_[j])) return false;
  return true;
}

ExactPullReport ExactPuller::run(const Deadline& deadline) {
  report_ = {};
  budget_ = options_.time_budget > 0.0 ? deadline.within(options_.time_budget) : deadline;
  double total = 0.0;
  for (const Trajectory& t : trajectories_) total += t.length();
  for (int pass = 0; pass < options_.max_passes && !out_of_budget(deadline); ++pass) {
    double saved = 0.0;
    for (int agent : pass_order()) {
      saved += sweep(agent, deadline);
      if (report_.budget_hit || report_.debug_failed) break;
    }
    ++report_.passes;
    if (report_.debug_failed || saved <= options_.min_pass_gain * total) break;
    total -= saved;
  }
  report_.pairs_tested = check_.pairs_tested();
  return report_;
}

}  // namespace taut::string_pull
