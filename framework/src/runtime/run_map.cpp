// Map changes during a run (runner.hpp, "Map changes"): cells close and
// reopen at window boundaries; agents caught on a closed cell walk out over
// closed cells, which nobody else enters; errands on closed cells wait;
// tasks whose every errand left is closed or cut off are dropped.
#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/spdlog.h>

#include <algorithm>
#include <array>
#include <deque>
#include <string>

#include "run_loop.hpp"
#include "taut/io/instance.hpp"

namespace taut {

namespace {

constexpr std::array<std::array<int, 2>, 4> kSides{{{0, -1}, {1, 0}, {0, 1}, {-1, 0}}};

spdlog::logger& log() {
  static const auto logger = [] {
    auto l = std::make_shared<spdlog::logger>("run", std::make_shared<spdlog::sinks::stderr_color_sink_mt>());
    l->set_pattern("[%n] %l: %v");
    return l;
  }();
  return *logger;
}

}  // namespace

bool RunLoop::reachable(CellId from, CellId to) const {
  if (!map_.free(to)) return false;
  return region_.empty() || !map_.free(from) || region_[std::size_t(from)] == region_[std::size_t(to)];
}

void RunLoop::change_cells(const FloorEvent& e, std::int64_t from) {
  ++stats_.map_changes;
  FloorEvent applied = e;
  applied.step = from;
  for (int y = e.y; y < e.y + e.h; ++y)
    for (int x = e.x; x < e.x + e.w; ++x) {
      if (grid_.blocked(x, y)) continue;  // a wall for good
      if (e.kind == FloorEvent::Kind::Unblock && map_.blocked(x, y)) {
        if (reopened_.empty()) reopened_.assign(grid_.size(), 0);
        reopened_[std::size_t(grid_.id(x, y))] = 1;
        reopened_until_ = plan_time_ + kReopenedFor;
      }
      map_.set_blocked(x, y, e.kind == FloorEvent::Kind::Block);
    }
  observer_.on_map_change(applied);
}

static bool overlap(const FloorEvent& a, const FloorEvent& b) {
  return a.x < b.x + b.w && b.x < a.x + a.w && a.y < b.y + b.h && b.y < a.y + a.h;
}

// File events: a block at step S is applied at the boundary whose window
// reaches S (plan time + length >= S: the window is planned on the closed
// map, and so is every later one), an unblock at the first boundary at or
// after S (plan time >= S); a due event waits for an earlier one of the
// file not due yet only where their cells overlap (so the file's order
// holds for every cell). Posted events at this boundary, from wall step
// `step` on.
void RunLoop::apply_map_changes(std::int64_t step, int length) {
  const Grid before = map_events_.empty() && posted_map_.empty() ? Grid{} : map_;
  bool changed = false;
  for (const FloorEvent& e : posted_map_) {
    change_cells(e, step);
    changed = true;
  }
  posted_map_.clear();
  std::vector<const FloorEvent*> waiting;  // earlier events not due yet
  for (std::size_t k = next_map_event_; k < map_events_.size(); ++k) {
    const FloorEvent& e = map_events_[k];
    if (map_done_[k]) continue;
    if (e.step > plan_time_ + length) break;  // sorted by step: nothing later is due
    const std::int64_t due = e.kind == FloorEvent::Kind::Block ? plan_time_ + length : plan_time_;
    bool held = e.step > due;
    for (const FloorEvent* w : waiting) held = held || overlap(*w, e);
    if (held) {
      waiting.push_back(&e);
      continue;
    }
    change_cells(e, e.step);
    changed = true;
    map_done_[k] = 1;
  }
  while (next_map_event_ < map_events_.size() && map_done_[next_map_event_]) ++next_map_event_;
  if (!changed) return;
  std::vector<CellId> cells;  // whose state changed
  closed_cells_.clear();
  for (CellId c = 0; c < CellId(map_.size()); ++c) {
    if (before.free(c) != map_.free(c)) cells.push_back(c);
    if (grid_.free(c) && !map_.free(c)) closed_cells_.push_back(c);
  }
  if (cells.empty()) return;
  std::vector<CellId> shut;
  for (CellId c : cells)
    if (!map_.free(c)) shut.push_back(c);
  cut_committed(shut);
  region_ = connected_components(map_, 8);
  stats_.tables_rebuilt += std::int64_t(distances_.forget(cells));
  drop_unreachable_tasks(step);
  need_assign_ = true;
}

bool RunLoop::unreachable(const std::vector<CellId>& errands) const {
  if (region_.empty()) return false;
  for (CellId c : errands)
    if (map_.free(c) && staffed_[std::size_t(region_[std::size_t(c)])]) return false;
  return true;
}

// Errands left that are all closed or in a region no agent stands in (an
// agent on a closed cell counts for the regions it can step out to).
void RunLoop::drop_unreachable_tasks(std::int64_t step) {
  staffed_.assign(map_.size() + 1, 0);
  for (std::size_t i = 0; i < n_; ++i) {
    const int x = grid_.x_of(pos_[i]), y = grid_.y_of(pos_[i]);
    for (int dy = -1; dy <= 1; ++dy)
      for (int dx = -1; dx <= 1; ++dx)
        if ((dx == 0 && dy == 0) || !map_.free(pos_[i])) {
          if (map_.free(x + dx, y + dy)) staffed_[std::size_t(region_[std::size_t(grid_.id(x + dx, y + dy))])] = 1;
        }
  }
  std::vector<std::int32_t> freed;
  const std::size_t dropped =
      board_.drop_tasks([&](const std::vector<CellId>& errands) { return unreachable(errands); }, freed);
  if (dropped == 0) return;
  stats_.unreachable_tasks += std::int64_t(dropped);
  log().warn("step {}: {} task(s) dropped: every errand they have left is closed or cut off from every agent",
             step, dropped);
}

void RunLoop::plan_exits(int length) {
  caught_.assign(n_, 0);
  if (closed_cells_.empty() && !had_caught_) return;
  std::vector<std::size_t> order;
  for (std::size_t i = 0; i < n_; ++i)
    if (!broken_[i] && !map_.free(pos_[i])) {
      caught_[i] = 1;
      order.push_back(i);
    }
  // Who is caught takes no new task; once out, it may (assign() again).
  if (!order.empty() || had_caught_) need_assign_ = true;
  had_caught_ = !order.empty();
  if (order.empty()) return;
  auto closed = [&](int x, int y) { return grid_.free(x, y) && map_.blocked(x, y); };
  // Free cells nobody holds or is reserved: where a caught agent may step out.
  std::vector<std::uint8_t> busy(grid_.size(), 0), here(grid_.size(), 0), target(grid_.size(), 0);
  for (std::size_t i = 0; i < n_; ++i) busy[std::size_t(pos_[i])] = 1;
  for (const auto& [c, owner] : reserved_) busy[std::size_t(c)] = 1;
  // Steps over closed cells (orthogonal moves) to the nearest such cell.
  exit_dist_.assign(grid_.size(), -1);
  std::deque<CellId> open;
  for (CellId c : closed_cells_)
    for (const auto& [dx, dy] : kSides)
      if (map_.free(grid_.x_of(c) + dx, grid_.y_of(c) + dy) &&
          !busy[std::size_t(grid_.id(grid_.x_of(c) + dx, grid_.y_of(c) + dy))]) {
        exit_dist_[std::size_t(c)] = 1;
        open.push_back(c);
        break;
      }
  while (!open.empty()) {
    const CellId c = open.front();
    open.pop_front();
    for (const auto& [dx, dy] : kSides) {
      const int x = grid_.x_of(c) + dx, y = grid_.y_of(c) + dy;
      if (!closed(x, y) || exit_dist_[std::size_t(grid_.id(x, y))] >= 0) continue;
      exit_dist_[std::size_t(grid_.id(x, y))] = exit_dist_[std::size_t(c)] + 1;
      open.push_back(grid_.id(x, y));
    }
  }
  auto dist = [&](CellId c) { return exit_dist_[std::size_t(c)] < 0 ? 1 << 30 : exit_dist_[std::size_t(c)]; };
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return dist(pos_[a]) < dist(pos_[b]); });
  std::vector<CellId> cur(n_, kNoCell);
  for (std::size_t i : order) {
    cur[i] = pos_[i];
    here[std::size_t(cur[i])] = 1;
    exit_path_[i].assign(1, pos_[i]);
  }
  // One cell a step, into a cell no caught agent stands on at the step's
  // start: every caught agent's disk stays inside the two squares of its
  // move, which no other move touches.
  for (int s = 1; s <= length; ++s) {
    std::vector<std::pair<std::size_t, CellId>> moves;
    for (std::size_t i : order) {
      const CellId c = cur[i];
      if (map_.free(c)) continue;  // out: it waits on its stand-in's cell
      const int k = exit_dist_[std::size_t(c)];
      if (k < 1) continue;
      for (const auto& [dx, dy] : kSides) {
        const int x = grid_.x_of(c) + dx, y = grid_.y_of(c) + dy;
        if (!grid_.in_bounds(x, y)) continue;
        const CellId d = grid_.id(x, y);
        const bool ok = k == 1 ? map_.free(d) && !busy[std::size_t(d)]
                               : closed(x, y) && exit_dist_[std::size_t(d)] == k - 1 && !here[std::size_t(d)] &&
                                     !target[std::size_t(d)];
        if (!ok) continue;
        target[std::size_t(d)] = 1;
        if (map_.free(d)) {
          busy[std::size_t(d)] = 1;
          reserved_.push_back({d, std::int32_t(i)});
        }
        moves.push_back({i, d});
        break;
      }
    }
    for (const auto& [i, d] : moves) {
      here[std::size_t(cur[i])] = 0;
      target[std::size_t(d)] = 0;
      cur[i] = d;
    }
    for (const auto& [i, d] : moves) here[std::size_t(d)] = 1;
    for (std::size_t i : order) exit_path_[i].push_back(cur[i]);
  }
}

void RunLoop::place_inactive(std::size_t i, int done, Configuration& at_k, std::size_t k) const {
  at_k[i] = caught_[i] && !broken_[i] ? exit_path_[i][std::min<std::size_t>(k, std::size_t(done))] : pos_[i];
}

Trajectory RunLoop::inactive_trajectory(std::size_t i, int done) const {
  Trajectory t;
  if (!caught_[i] || broken_[i]) {
    const Vec2 c = cell_centre(grid_, pos_[i]);
    t.waypoints = {{double(plan_time_), c.x(), c.y()}, {double(plan_time_ + done), c.x(), c.y()}};
    return t;
  }
  for (int k = 0; k <= done; ++k) {
    const Vec2 c = cell_centre(grid_, exit_path_[i][std::size_t(k)]);
    t.waypoints.push_back({double(plan_time_ + k), c.x(), c.y()});
  }
  return t;
}

}  // namespace taut
