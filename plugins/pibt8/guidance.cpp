#include "guidance.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdlib>

namespace taut::pibt8 {

namespace {
constexpr std::uint32_t kNone = 0xFFFFFFFFu;
// Path cells around the agent's position that h() looks at.
constexpr int kBehind = 2, kAhead = 4;
std::uint32_t move_cost(int m) { return is_diagonal(m) ? kDiagonalCost : kOrthogonalCost; }
}  // namespace

void Guidance::attach(const GridMoves& moves, std::size_t agents, const GuidanceOptions& options) {
  options_ = options;
  contra_cost_ = std::uint32_t(std::lround(options.contraflow * kOrthogonalCost));
  vertex_cost_ = std::uint32_t(std::lround(options.vertex * kOrthogonalCost));
  weight_ = options.weight;
  penalty_cap_ = std::uint32_t(std::lround(options.cap * kOrthogonalCost));
  one_way_cost_ = std::uint32_t(std::lround(options.one_way * kOrthogonalCost));
  crowd_cost_ = std::uint32_t(std::lround(std::min(options.crowd, 1000.0) * kOrthogonalCost));
  if (moves_ == &moves && guides_.size() == agents && through_.size() == moves.size()) return;
  moves_ = &moves;
  guides_.assign(agents, Guide{});
  flow_.assign(moves.size() * 8, 0);
  through_.assign(moves.size(), 0);
  g_.assign(moves.size(), 0);
  stamp_.assign(moves.size(), 0);
  parent_.assign(moves.size(), 0);
  generation_ = 0;
  refresh_next_ = 0;
  round_ = {};
}

std::size_t Guidance::bytes() const {
  std::size_t b = guides_.capacity() * sizeof(Guide) + flow_.capacity() * 2 +
                  through_.capacity() * 2 + g_.capacity() * 4 + stamp_.capacity() * 4 +
                  parent_.capacity() + open_.capacity() * sizeof(open_[0]);
  for (const Guide& g : guides_) b += g.cells.capacity() * 4 + g.rem.capacity() * 4;
  return b;
}

std::uint32_t Guidance::step_distance(CellId a, CellId b) const {
  const int dx = std::abs(moves_->x_of(a) - moves_->x_of(b));
  const int dy = std::abs(moves_->y_of(a) - moves_->y_of(b));
  if (moves_->connectivity() == 4) return std::uint32_t(dx + dy) * kOrthogonalCost;
  const int lo = std::min(dx, dy), hi = std::max(dx, dy);
  return std::uint32_t(lo) * kDiagonalCost + std::uint32_t(hi - lo) * kOrthogonalCost;
}

std::uint32_t Guidance::lane_cost(CellId u, int m) const {
  if (one_way_cost_ == 0) return 0;
  const int x = moves_->x_of(u), y = moves_->y_of(u);
  const int dx = kMoves[m].dx, dy = kMoves[m].dy;
  std::uint32_t c = 0;
  // Even bands of rows run east (dx > 0), odd ones west; even bands of
  // columns run south (dy > 0), odd ones north.
  if (dx != 0 && (dx > 0) != ((y / options_.lane_rows) % 2 == 0)) c += one_way_cost_;
  if (dy != 0 && (dy > 0) != ((x / options_.lane_columns) % 2 == 0)) c += one_way_cost_;
  return c;
}

void Guidance::measure_crowds(const CrowdMap& crowds) {
  crowd_.assign(moves_->size(), 0);
  const double t = options_.crowd_threshold;
  for (std::size_t c = 0; c < crowd_.size() && c < crowds.size(); ++c) {
    const double share = crowds.share(CellId(c));
    if (share > t)
      crowd_[c] = std::uint16_t(std::min(65535.0, std::round(crowd_cost_ * (share - t) / (1.0 - t))));
  }
}

std::uint32_t Guidance::path_value(const Guide& g, CellId c, const DistanceTable& table) const {
  const int n = int(g.cells.size());
  const int lo = std::max(0, int(g.cursor) - kBehind), hi = std::min(n - 1, int(g.cursor) + kAhead);
  for (int j = hi; j >= lo; --j)  // rem falls along the path: the furthest copy is the best
    if (g.cells[j] == c) return g.rem[j];
  // Off the path: its exact distance to the goal, shifted by how much longer
  // the path is than the shortest one from the agent's path cell, plus a
  // step for leaving the path.
  const CellId at = g.cells[g.cursor];
  const std::uint32_t d = table.at(c), shortest = table.at(at);
  if (d == DistanceTable::kUnreachable || shortest == DistanceTable::kUnreachable) return d;
  return d + (g.rem[g.cursor] - std::min(g.rem[g.cursor], shortest)) + kOrthogonalCost;
}

void Guidance::advance(const CellId* at) {
  for (std::size_t i = 0; i < guides_.size(); ++i) {
    Guide& g = guides_[i];
    if (g.cells.empty()) {
      g.near = false;
      continue;
    }
    const CellId u = at[i];
    const std::uint32_t n = std::uint32_t(g.cells.size());
    const std::uint32_t last = std::min(n - 1, g.cursor + 2 * kAhead);
    std::uint32_t found = kNone;
    for (std::uint32_t j = g.cursor; j <= last; ++j)
      if (g.cells[j] == u) {
        found = j;
        break;
      }
    if (found != kNone) {
      // The walked part no longer loads the map.
      for (std::uint32_t j = g.cursor; j < found; ++j) {
        const CellId a = g.cells[j], b = g.cells[j + 1];
        const int m = move_index(moves_->x_of(b) - moves_->x_of(a), moves_->y_of(b) - moves_->y_of(a));
        --flow_[std::size_t(a) * 8 + std::size_t(m - 1)];
        --through_[b];
      }
      g.cursor = found;
      g.near = true;
      continue;
    }
    // Next to the path around its position (pushed aside or back): still guided.
    g.near = false;
    const std::uint32_t lo = g.cursor >= 1 ? g.cursor - 1 : 0, hi = std::min(n - 1, g.cursor + 1);
    for (std::uint32_t j = lo; j <= hi && !g.near; ++j)
      g.near = step_distance(u, g.cells[j]) <= kDiagonalCost;
  }
}

void Guidance::add_flow(const Guide& g, std::uint32_t from, int sign) {
  for (std::size_t j = from; j + 1 < g.cells.size(); ++j) {
    const CellId a = g.cells[j], b = g.cells[j + 1];
    const int m = move_index(moves_->x_of(b) - moves_->x_of(a), moves_->y_of(b) - moves_->y_of(a));
    flow_[std::size_t(a) * 8 + std::size_t(m - 1)] += std::uint16_t(sign);
    through_[b] += std::uint16_t(sign);
  }
}

GuidanceStats Guidance::update(const CellId* at, const std::vector<CellId>& goals,
                               const std::vector<const DistanceTable*>& tables,
                               const CrowdMap* crowds) {
  GuidanceStats stats;
  const std::size_t n = guides_.size();
  if (n == 0) return stats;
  if (crowd_cost_ > 0 && crowds) measure_crowds(*crowds);
  else crowd_.clear();
  // Groups: 1 goal changed (or no path), 2 off its path, 3 refreshed.
  redo_.assign(n, 0);
  for (std::size_t i = 0; i < n; ++i) {
    const Guide& g = guides_[i];
    redo_[i] = g.cells.empty() || g.goal != goals[i] ? 1 : !g.near ? 2 : 0;
  }
  std::size_t refresh = std::min<std::size_t>(std::size_t(std::max(0, options_.refresh)), n);
  for (std::size_t k = 0; k < n && refresh > 0; ++k) {
    const std::size_t i = (refresh_next_ + k) % n;
    if (redo_[i] == 0) redo_[i] = 3, --refresh;
    if (refresh == 0) refresh_next_ = (i + 1) % n;
  }
  budget_left_ = options_.expansions > 0 ? options_.expansions : INT64_MAX;
  for (int group = 1; group <= 3; ++group) {
    const std::size_t first = round_[group - 1] % n;
    for (std::size_t k = 0; k < n; ++k) {
      const std::size_t i = (first + k) % n;
      if (redo_[i] != group) continue;
      if (budget_left_ <= 0) {  // the rest waits; this group resumes here
        round_[group - 1] = i;
        break;
      }
      Guide& g = guides_[i];
      add_flow(g, g.cursor, -1);
      search(at[i], goals[i], *tables[i], g, stats);
      add_flow(g, 0, +1);
      redo_[i] = 0;
    }
    if (budget_left_ <= 0) break;
  }
  // Paths to an old goal must not guide.
  for (std::size_t i = 0; i < n; ++i) {
    guides_[i].current = guides_[i].goal == goals[i];
    stats.deferred += redo_[i] != 0;
  }
  return stats;
}

void Guidance::finish(Guide& g) {
  const std::size_t n = g.cells.size();
  g.rem.assign(n, 0);
  for (std::size_t j = n - 1; j-- > 0;) {
    const CellId a = g.cells[j], b = g.cells[j + 1];
    const int m = move_index(moves_->x_of(b) - moves_->x_of(a), moves_->y_of(b) - moves_->y_of(a));
    g.rem[j] = g.rem[j + 1] + move_cost(m);
  }
  g.cursor = 0;
  g.near = true;
  g.cells.shrink_to_fit();
  g.rem.shrink_to_fit();
}

void Guidance::shortest(CellId start, CellId goal, const DistanceTable& table, Guide& g) {
  g.cells.clear();
  g.cells.push_back(start);
  for (CellId u = start; u != goal;) {
    CellId best = kNoCell;
    std::uint32_t best_d = table.at(u);
    for (std::uint32_t mask = moves_->mask(u) & ~1u; mask != 0; mask &= mask - 1) {
      const CellId v = moves_->target(u, __builtin_ctz(mask));
      const std::uint32_t d = table.at(v);
      if (d < best_d) best_d = d, best = v;
    }
    if (best == kNoCell) break;  // unreachable: stay where it is
    g.cells.push_back(u = best);
  }
}

void Guidance::search(CellId start, CellId goal, const DistanceTable& table, Guide& g,
                      GuidanceStats& stats) {
  ++stats.paths;
  g.goal = goal;
  const std::uint32_t h0 = table.at(start);
  if (h0 == DistanceTable::kUnreachable || start == goal) {
    g.cells.assign(1, start);
    finish(g);
    return;
  }
  if (++generation_ == 0) {
    std::fill(stamp_.begin(), stamp_.end(), 0);
    generation_ = 1;
  }
  // Budget: a few times the cells of the shortest path.
  const std::int64_t budget = 8 * std::int64_t(h0 / kOrthogonalCost) + 512;
  std::int64_t expanded = 0;
  // Key: f, then deeper first; a min-heap.
  auto key = [](std::uint32_t f, std::uint32_t gv) {
    return (std::uint64_t(f) << 32) | std::uint64_t(~gv);
  };
  open_.clear();
  g_[start] = 0;
  stamp_[start] = generation_;
  parent_[start] = 0;
  open_.push_back({key(std::uint32_t(weight_ * h0), 0), start});
  bool found = false;
  const auto greater = [](const auto& a, const auto& b) { return a.first > b.first; };
  while (!open_.empty()) {
    std::pop_heap(open_.begin(), open_.end(), greater);
    const auto [k, u] = open_.back();
    open_.pop_back();
    const std::uint32_t gu = ~std::uint32_t(k);
    if (gu != g_[u]) continue;  // superseded
    if (u == goal) {
      found = true;
      break;
    }
    if (++expanded > budget) break;
    for (std::uint32_t mask = moves_->mask(u) & ~1u; mask != 0; mask &= mask - 1) {
      const int m = __builtin_ctz(mask);
      const CellId v = moves_->target(u, m);
      const std::uint32_t hv = table.at(v);
      if (hv == DistanceTable::kUnreachable) continue;
      // The contraflow pairs and the vertex load this path would add.
      const std::uint32_t same = flow_[std::size_t(u) * 8 + std::size_t(m - 1)];
      const std::uint32_t opposite = flow_[std::size_t(v) * 8 + std::size_t(opposite_move(m) - 1)];
      const std::uint32_t cost =
          move_cost(m) + lane_cost(u, m) + (crowd_.empty() ? 0u : crowd_[v]) +
          std::min(penalty_cap_, contra_cost_ * (same + 1) * opposite + vertex_cost_ * through_[v]);
      const std::uint32_t gv = gu + cost;
      if (stamp_[v] == generation_ && g_[v] <= gv) continue;
      stamp_[v] = generation_;
      g_[v] = gv;
      parent_[v] = std::uint8_t(m);
      open_.push_back({key(gv + std::uint32_t(weight_ * hv), gv), v});
      std::push_heap(open_.begin(), open_.end(), greater);
    }
  }
  stats.expansions += expanded;
  budget_left_ -= expanded;
  if (!found) {
    ++stats.fallbacks;
    shortest(start, goal, table, g);
    finish(g);
    return;
  }
  g.cells.clear();
  for (CellId v = goal; v != start; v = moves_->target(v, opposite_move(parent_[v])))
    g.cells.push_back(v);
  g.cells.push_back(start);
  std::reverse(g.cells.begin(), g.cells.end());
  finish(g);
}

}  // namespace taut::pibt8
