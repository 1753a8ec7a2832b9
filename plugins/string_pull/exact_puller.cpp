#include "exact_puller.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <span>

#include "taut/core/validator.hpp"

namespace taut::string_pull {

namespace {

constexpr double kGainEps = 1e-9;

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

bool ExactPuller::frozen_inside(int agent, double from, double to) const {
  if (frozen_.empty()) return false;
  const std::vector<double>& f = frozen_[agent];
  auto it = std::upper_bound(f.begin(), f.end(), from + kGainEps);
  return it != f.end() && *it < to - kGainEps;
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
    int refusals = 0;
    for (int b = a + 2; b <= n; ++b) {
      if (frozen_inside(agent, w[a].t, w[b].t) || out_of_budget(deadline)) break;
      if (stretch_length(w, a, b) - (w[b].pos() - w[a].pos()).norm() <= kGainEps) {
        best = b;  // already straight: nothing to test, nothing to gain
        changed = false;
        continue;
      }
      if (!segment_clear(grid_, w[a].pos(), w[b].pos(), r)) break;
      std::vector<Waypoint> s = try_shortcut(agent, w, a, b);
      if (s.empty()) {
        if (++refusals > options_.lookahead) break;
        continue;
      }
      refusals = 0;
      best = b;
      changed = true;
      best_stretch = std::move(s);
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
  if (saved <= 0.0) return 0.0;
  const double from = w.front().t, to = w.back().t;
  trajectories_[agent].waypoints = std::move(out);
  check_.committed(agent, from, to);
  if (options_.debug_check && !brute_force_ok(agent)) report_.debug_failed = true;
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
