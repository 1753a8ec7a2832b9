#include "moving_obstacles.hpp"

#include <algorithm>

namespace taut::sipp {

void MovingObstacles::collect(int self, const Vec2& lo, const Vec2& hi, double margin, double from,
                              double to, std::vector<ObstaclePiece>& out) const {
  out.clear();
  index_.query(lo, hi, margin, from, to, hits_);
  for (const IndexHit& h : hits_) {
    if (h.agent == self) continue;
    const Trajectory& tr = trajectories_[h.agent];
    const double r = radii_[h.agent];
    const auto& w = tr.waypoints;
    auto near = [&](const Vec2& p) { return (p - p.cwiseMax(lo).cwiseMin(hi)).norm() <= margin; };
    if (h.window == IndexHit::kBefore) {
      if (near(w.front().pos()))
        out.push_back({-kForever, std::min(to, tr.start_time()), w.front().pos(), Vec2::Zero(), r, h.agent});
      continue;
    }
    if (h.window == IndexHit::kAfter) {
      if (near(w.back().pos()))
        out.push_back({std::max(from, tr.end_time()), kForever, w.back().pos(), Vec2::Zero(), r, h.agent});
      continue;
    }
    // The pieces of this agent inside window h.window and [from, to].
    const double s = std::max(from, index_.window_start(h.window));
    const double e = std::min(to, index_.window_start(h.window + 1));
    if (!(s < e)) continue;
    auto it = std::upper_bound(w.begin(), w.end(), s,
                               [](double t, const Waypoint& p) { return t < p.t; });
    if (it == w.begin()) ++it;  // s before the first waypoint: the rest entry covers it
    for (; it != w.end(); ++it) {
      const Waypoint& p = *(it - 1);
      const Waypoint& q = *it;
      const double a = std::max(s, p.t), b = std::min(e, q.t);
      if (a < b) {
        const Vec2 v = (q.pos() - p.pos()) / (q.t - p.t);
        const Vec2 pa = p.pos() + v * (a - p.t), pb = p.pos() + v * (b - p.t);
        // Keep the piece only if its box comes within the margin of the query box.
        const Vec2 gap = (pa.cwiseMin(pb) - hi).cwiseMax(lo - pa.cwiseMax(pb)).cwiseMax(0.0);
        if (gap.norm() <= margin) out.push_back({a, b, pa, v, r, h.agent});
      }
      if (q.t >= e) break;
    }
  }
}

}  // namespace taut::sipp
