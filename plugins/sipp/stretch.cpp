#include "stretch.hpp"

#include <algorithm>
#include <cmath>

namespace taut::sipp {

namespace {
constexpr double kSame = 1e-9;  // positions and times closer than this are equal
}

RawPath::RawPath(const Grid& grid, const DiscretePlan& raw, std::size_t agent, double t0)
    : t0_(t0) {
  cells_ = raw.path(agent);
  for (CellId c : cells_) pos_.push_back(cell_centre(grid, c));
  for (int k = 1; k < static_cast<int>(cells_.size()); ++k)
    if (cells_[k] != cells_[k - 1]) last_move_ = k;
}

std::vector<int> RawPath::anchors(const Trajectory& tr) const {
  std::vector<int> out;
  for (int k = 0; k <= steps(); ++k)
    if ((tr.at(time(k)) - pos_[k]).norm() <= kSame) out.push_back(k);
  return out;
}

bool RawPath::follows_step(const Trajectory& tr, int k) const {
  if (k < 0 || k >= steps()) return false;
  const double s = time(k), e = time(k + 1);
  if ((tr.at(s) - pos_[k]).norm() > kSame || (tr.at(e) - pos_[k + 1]).norm() > kSame) return false;
  for (const Waypoint& w : tr.waypoints) {
    if (w.t <= s || w.t >= e) continue;
    const Vec2 expect = pos_[k] + (pos_[k + 1] - pos_[k]) * (w.t - s);
    if ((w.pos() - expect).norm() > kSame) return false;
  }
  return true;
}

bool RawPath::follows_at(const Trajectory& tr, double t) const {
  const double k = std::floor(t - t0_);
  if (k < 0) return (tr.at(t) - pos_.front()).norm() <= kSame && tr.start_time() >= t - kSame;
  if (k >= steps()) return (tr.at(t) - pos_.back()).norm() <= kSame && tr.end_time() <= t + kSame;
  return follows_step(tr, static_cast<int>(k));
}

std::vector<Waypoint> RawPath::waypoints(int k0, int k1) const {
  if (k1 < 0) k1 = std::max(k0, last_move_);
  std::vector<Waypoint> w;
  for (int k = k0; k <= k1; ++k) {
    const Waypoint p{time(k), pos_[k].x(), pos_[k].y()};
    if (w.size() >= 2 && w[w.size() - 1].pos() == p.pos() && w[w.size() - 2].pos() == p.pos()) {
      w.back().t = p.t;  // still waiting: stretch the resting piece
    } else {
      w.push_back(p);
    }
  }
  return w;
}

Trajectory RawPath::whole() const { return Trajectory{waypoints(0, -1)}; }

StretchEnds stretch_ends(const RawPath& rp, const Trajectory& tr, double contact, int start_anchors,
                         double rejoin_window, int max_rejoins) {
  constexpr double kGap = 1e-6;  // anchors this close to the contact do not count
  StretchEnds out;
  const std::vector<int> anchors = rp.anchors(tr);
  double back = 2.0;
  for (auto it = anchors.rbegin(); it != anchors.rend(); ++it) {
    if (static_cast<int>(out.starts.size()) >= start_anchors) break;
    const double t = rp.time(*it);
    if (t > contact - kGap) continue;
    if (out.starts.empty() || t <= rp.time(out.starts.back()) - back) {
      if (!out.starts.empty()) back *= 2.0;
      out.starts.push_back(*it);
    }
  }
  std::vector<int> after, within;
  for (int k : anchors)
    if (rp.time(k) > contact + kGap) after.push_back(k);
  for (int k : after)
    if (rp.time(k) <= contact + rejoin_window) within.push_back(k);
  if (within.empty() && !after.empty()) within.push_back(after.front());
  const int m = static_cast<int>(within.size());
  const int keep = std::min(m, std::max(1, max_rejoins));
  for (int i = 0; i < keep; ++i) {
    const int idx = keep == 1 ? 0 : static_cast<int>(std::lround(i * (m - 1.0) / (keep - 1.0)));
    if (out.rejoins.empty() || out.rejoins.back() != within[idx]) out.rejoins.push_back(within[idx]);
  }
  const bool goal_is_raw = !tr.empty() && (tr.waypoints.back().pos() - rp.pos(rp.steps())).norm() < kSame;
  out.to_end = goal_is_raw && (after.empty() || tr.end_time() <= contact + rejoin_window);
  return out;
}

void splice(Trajectory& tr, const std::vector<Waypoint>& middle, double ta, double tb) {
  std::vector<Waypoint> out;
  for (const Waypoint& w : tr.waypoints)
    if (w.t < ta - kSame) out.push_back(w);
  out.insert(out.end(), middle.begin(), middle.end());
  if (tb != kForever)
    for (const Waypoint& w : tr.waypoints)
      if (w.t > tb + kSame) out.push_back(w);
  tr.waypoints = std::move(out);
}

double remaining_length(const Trajectory& tr, double t) {
  const auto& w = tr.waypoints;
  if (w.empty() || t >= tr.end_time()) return 0.0;
  double sum = 0.0;
  Vec2 prev = tr.at(t);
  for (const Waypoint& p : w) {
    if (p.t <= t) continue;
    sum += (p.pos() - prev).norm();
    prev = p.pos();
  }
  return sum;
}

}  // namespace taut::sipp
