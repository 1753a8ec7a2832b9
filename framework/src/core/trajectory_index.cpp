#include "taut/core/trajectory_index.hpp"

#include <algorithm>
#include <cmath>

namespace taut {

namespace {
// Window numbers of the resting entries; kept apart from the unit windows.
constexpr std::int32_t kRestBefore = 0x7ffffffe;
constexpr std::int32_t kRestAfter = 0x7fffffff;
constexpr std::int32_t kMaxWindow = 0x3fffffff;
}  // namespace

TrajectoryIndex::TrajectoryIndex(const Grid& grid, const std::vector<Trajectory>& trajectories,
                                 double t0, int bucket_cells, double window)
    : trajectories_(trajectories),
      t0_(t0),
      bucket_(std::max(1, bucket_cells)),
      window_(window > 0.0 ? window : 1.0) {
  nbx_ = (grid.width() + bucket_ - 1) / bucket_;
  nby_ = (grid.height() + bucket_ - 1) / bucket_;
  for (int i = 0; i < static_cast<int>(trajectories.size()); ++i) {
    const auto& w = trajectories[i].waypoints;
    if (w.empty()) continue;
    max_window_ = std::max(max_window_, window_of(w.back().t));
    add_rest(i, w.front().pos(), kRestBefore, base_);
    add_rest(i, w.back().pos(), kRestAfter, base_);
    for (std::size_t k = 0; k + 1 < w.size(); ++k) add_piece(i, w[k], w[k + 1], base_);
  }
  std::sort(base_.begin(), base_.end());
  base_.erase(std::unique(base_.begin(), base_.end()), base_.end());
}

int TrajectoryIndex::bx(double x) const {
  return std::clamp(static_cast<int>(std::floor((x + 0.5) / bucket_)), 0, nbx_ - 1);
}
int TrajectoryIndex::by(double y) const {
  return std::clamp(static_cast<int>(std::floor((y + 0.5) / bucket_)), 0, nby_ - 1);
}
std::int32_t TrajectoryIndex::window_of(double t) const {
  const double w = std::floor((t - t0_) / window_);
  if (!(w > 0.0)) return 0;
  return static_cast<std::int32_t>(std::min(w, static_cast<double>(kMaxWindow)));
}

void TrajectoryIndex::add_rest(int agent, const Vec2& p, std::int32_t which,
                               std::vector<std::pair<Key, int>>& out) const {
  out.emplace_back(key(by(p.y()) * nbx_ + bx(p.x()), which), agent);
}

void TrajectoryIndex::add_piece(int agent, const Waypoint& p, const Waypoint& q,
                                std::vector<std::pair<Key, int>>& out) const {
  const std::int32_t w0 = window_of(p.t), w1 = window_of(q.t);
  for (std::int32_t w = w0; w <= w1; ++w) {
    // The part of the piece inside window w.
    const double s = std::max(p.t, window_start(w)), e = std::min(q.t, window_start(w + 1));
    const double dt = q.t - p.t;
    const Vec2 a = p.pos() + (q.pos() - p.pos()) * std::clamp((s - p.t) / dt, 0.0, 1.0);
    const Vec2 b = p.pos() + (q.pos() - p.pos()) * std::clamp((e - p.t) / dt, 0.0, 1.0);
    const int x0 = bx(std::min(a.x(), b.x())), x1 = bx(std::max(a.x(), b.x()));
    const int y0 = by(std::min(a.y(), b.y())), y1 = by(std::max(a.y(), b.y()));
    for (int y = y0; y <= y1; ++y)
      for (int x = x0; x <= x1; ++x) out.emplace_back(key(y * nbx_ + x, w), agent);
  }
}

void TrajectoryIndex::insert(int agent, double from, double to) {
  const auto& w = trajectories_[agent].waypoints;
  std::vector<std::pair<Key, int>> fresh;
  for (std::size_t k = 0; k + 1 < w.size(); ++k)
    if (w[k + 1].t >= from && w[k].t <= to) add_piece(agent, w[k], w[k + 1], fresh);
  if (!w.empty()) {
    max_window_ = std::max(max_window_, window_of(w.back().t));
    add_rest(agent, w.back().pos(), kRestAfter, fresh);
    add_rest(agent, w.front().pos(), kRestBefore, fresh);
  }
  std::sort(fresh.begin(), fresh.end());
  fresh.erase(std::unique(fresh.begin(), fresh.end()), fresh.end());
  for (const auto& [k, a] : fresh) {
    if (std::binary_search(base_.begin(), base_.end(), std::pair<Key, int>{k, a})) continue;
    bool known = false;
    for (auto [it, end] = added_.equal_range(k); it != end && !known; ++it) known = it->second == a;
    if (!known) added_.emplace(k, a);
  }
}

void TrajectoryIndex::query(const Vec2& lo, const Vec2& hi, double margin, double from, double to,
                            std::vector<IndexHit>& out) const {
  out.clear();
  const int x0 = bx(lo.x() - margin), x1 = bx(hi.x() + margin);
  const int y0 = by(lo.y() - margin), y1 = by(hi.y() + margin);
  const std::int32_t w0 = window_of(from);
  const std::int32_t w1 = std::min(window_of(std::min(to, window_start(kMaxWindow))), max_window_);
  auto scan = [&](Key k0, Key k1) {
    auto it = std::lower_bound(base_.begin(), base_.end(), std::pair<Key, int>{k0, -1});
    for (; it != base_.end() && it->first <= k1; ++it)
      out.push_back({it->second, static_cast<std::int32_t>(it->first & 0xffffffffu)});
    for (auto jt = added_.lower_bound(k0); jt != added_.end() && jt->first <= k1; ++jt)
      out.push_back({jt->second, static_cast<std::int32_t>(jt->first & 0xffffffffu)});
  };
  for (int y = y0; y <= y1; ++y)
    for (int x = x0; x <= x1; ++x) {
      const int b = y * nbx_ + x;
      if (w0 <= w1) scan(key(b, w0), key(b, w1));
      scan(key(b, kRestBefore), key(b, kRestAfter));
    }
  // Keep resting entries only where the rest overlaps [from, to].
  std::erase_if(out, [&](IndexHit& h) {
    const Trajectory& tr = trajectories_[h.agent];
    if (h.window == kRestBefore) {
      h.window = IndexHit::kBefore;
      return !(from <= tr.start_time());
    }
    if (h.window == kRestAfter) {
      h.window = IndexHit::kAfter;
      return !(to >= tr.end_time());
    }
    return false;
  });
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
}

}  // namespace taut
