#include "taut/core/trajectory_index.hpp"

#include <algorithm>
#include <cmath>

namespace taut {

namespace {
constexpr std::int32_t kMaxWindow = 0x3fffffff;
constexpr std::size_t kMaxCells = std::size_t{1} << 22;  // lists stored at most
}  // namespace

TrajectoryIndex::TrajectoryIndex(const Grid& grid, const std::vector<Trajectory>& trajectories,
                                 double t0, int bucket_cells, double window)
    : trajectories_(trajectories),
      t0_(t0),
      bucket_(std::max(1, bucket_cells)),
      window_(window > 0.0 ? window : 1.0) {
  nbx_ = std::max(1, (grid.width() + bucket_ - 1) / bucket_);
  nby_ = std::max(1, (grid.height() + bucket_ - 1) / bucket_);
  const std::size_t buckets = static_cast<std::size_t>(nbx_) * nby_;
  window_cap_ = static_cast<std::int32_t>(std::max<std::size_t>(1, kMaxCells / buckets) - 1);
  rest_before_.resize(buckets);
  rest_after_.resize(buckets);
  for (const Trajectory& t : trajectories)
    if (!t.empty()) max_window_ = std::max(max_window_, window_of(t.waypoints.back().t));
  cells_.resize(static_cast<std::size_t>(std::min(max_window_, window_cap_) + 1) * buckets, 0);
  for (int i = 0; i < static_cast<int>(trajectories.size()); ++i) insert(i, -INFINITY, INFINITY);
}

inline int TrajectoryIndex::bx(double x) const {
  return std::clamp(static_cast<int>(std::floor((x + 0.5) / bucket_)), 0, nbx_ - 1);
}
inline int TrajectoryIndex::by(double y) const {
  return std::clamp(static_cast<int>(std::floor((y + 0.5) / bucket_)), 0, nby_ - 1);
}
inline std::int32_t TrajectoryIndex::window_of(double t) const {
  const double w = std::floor((t - t0_) / window_);
  if (!(w > 0.0)) return 0;
  return static_cast<std::int32_t>(std::min(w, static_cast<double>(kMaxWindow)));
}

std::uint32_t& TrajectoryIndex::cell(int b, std::int32_t w) {
  const std::size_t buckets = rest_before_.size();
  const std::size_t need = static_cast<std::size_t>(std::min(w, window_cap_) + 1) * buckets;
  if (cells_.size() < need) cells_.resize(need, 0);
  return cells_[static_cast<std::size_t>(std::min(w, window_cap_)) * buckets + b];
}

inline std::uint32_t TrajectoryIndex::find_cell(int b, std::int32_t w) const {
  const std::size_t k = static_cast<std::size_t>(std::min(w, window_cap_)) * rest_before_.size() + b;
  return k < cells_.size() ? cells_[k] : 0;
}

void TrajectoryIndex::add(std::uint32_t& list, int agent) {
  int* free_slot = nullptr;
  for (std::uint32_t c = list; c != 0; c = chunks_[c - 1].next)
    for (int& a : chunks_[c - 1].agent) {
      if (a == agent) return;
      if (a < 0 && free_slot == nullptr) free_slot = &a;
    }
  if (free_slot != nullptr) {
    *free_slot = agent;
    return;
  }
  Chunk fresh;
  std::fill(std::begin(fresh.agent), std::end(fresh.agent), -1);
  fresh.agent[0] = agent;
  fresh.next = list;
  chunks_.push_back(fresh);
  list = static_cast<std::uint32_t>(chunks_.size());
}

void TrajectoryIndex::add(std::vector<int>& list, int agent) {
  if (std::find(list.begin(), list.end(), agent) == list.end()) list.push_back(agent);
}

void TrajectoryIndex::add_piece(int agent, const Waypoint& p, const Waypoint& q) {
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
      for (int x = x0; x <= x1; ++x) add(cell(y * nbx_ + x, w), agent);
    if (w >= window_cap_) break;  // later windows share the last list
  }
}

void TrajectoryIndex::insert(int agent, double from, double to) {
  const auto& w = trajectories_[agent].waypoints;
  if (w.empty()) return;
  for (std::size_t k = 0; k + 1 < w.size(); ++k)
    if (w[k + 1].t >= from && w[k].t <= to) add_piece(agent, w[k], w[k + 1]);
  max_window_ = std::max(max_window_, window_of(w.back().t));
  add(rest_after_[by(w.back().y) * nbx_ + bx(w.back().x)], agent);
  add(rest_before_[by(w.front().y) * nbx_ + bx(w.front().x)], agent);
}

void TrajectoryIndex::query(const Vec2& lo, const Vec2& hi, double margin, double from, double to,
                            std::vector<IndexHit>& out) const {
  out.clear();
  const int x0 = bx(lo.x() - margin), x1 = bx(hi.x() + margin);
  const int y0 = by(lo.y() - margin), y1 = by(hi.y() + margin);
  const std::int32_t w0 = window_of(from);
  const std::int32_t w1 = std::min(window_of(std::min(to, window_start(kMaxWindow))), max_window_);
  for (int y = y0; y <= y1; ++y)
    for (int x = x0; x <= x1; ++x) {
      const int b = y * nbx_ + x;
      for (std::int32_t w = w0; w <= w1; ++w) {
        const std::uint32_t c = find_cell(b, w);
        if (c == 0) continue;
        if (w < window_cap_) {
          for_each_agent(c, [&](int a) { out.push_back({a, w}); });
          continue;
        }
        // The shared last list: its agents may be in any window from here on.
        for_each_agent(c, [&](int a) {
          for (std::int32_t v = w; v <= w1; ++v) out.push_back({a, v});
        });
        break;
      }
      // Resting entries only where the rest overlaps [from, to].
      for (int a : rest_before_[b])
        if (from <= trajectories_[a].start_time()) out.push_back({a, IndexHit::kBefore});
      for (int a : rest_after_[b])
        if (to >= trajectories_[a].end_time()) out.push_back({a, IndexHit::kAfter});
    }
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
}

TrajectoryIndex::Buckets TrajectoryIndex::buckets(const Vec2& lo, const Vec2& hi, double margin) const {
  return {bx(lo.x() - margin), by(lo.y() - margin), bx(hi.x() + margin), by(hi.y() + margin)};
}

void TrajectoryIndex::query_agents(const Buckets& box, double from, double to, std::vector<int>& out,
                                   std::vector<char>& seen) const {
  out.clear();
  auto take = [&](int a) {
    if (!seen[a]) {
      seen[a] = 1;
      out.push_back(a);
    }
  };
  const std::int32_t w0 = window_of(from);
  const std::int32_t w1 = std::min(window_of(std::min(to, window_start(kMaxWindow))), max_window_);
  // Gather the lists first and prefetch their first chunks, so their cache
  // misses overlap.
  constexpr int kGather = 32;
  std::uint32_t lists[kGather];
  int n = 0;
  auto gather = [&](std::uint32_t c) {
    if (n == kGather) {
      for (int k = 0; k < n; ++k) for_each_agent(lists[k], take);
      n = 0;
    }
    __builtin_prefetch(&chunks_[c - 1]);
    lists[n++] = c;
  };
  for (int y = box.y0; y <= box.y1; ++y)
    for (int x = box.x0; x <= box.x1; ++x) {
      const int b = y * nbx_ + x;
      // As query(): the shared last list stands for every window from there on.
      for (std::int32_t w = w0; w <= w1; ++w) {
        const std::uint32_t c = find_cell(b, w);
        if (c == 0) continue;
        gather(c);
        if (w >= window_cap_) break;
      }
    }
  for (int k = 0; k < n; ++k) for_each_agent(lists[k], take);
  for (int y = box.y0; y <= box.y1; ++y)
    for (int x = box.x0; x <= box.x1; ++x) {
      const int b = y * nbx_ + x;
      for (int a : rest_before_[b])
        if (from <= trajectories_[a].start_time()) take(a);
      for (int a : rest_after_[b])
        if (to >= trajectories_[a].end_time()) take(a);
    }
  for (int a : out) seen[a] = 0;
  std::sort(out.begin(), out.end());
}

}  // namespace taut
