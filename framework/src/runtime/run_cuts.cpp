// Cutting committed steps when cells close (runner.hpp, "Map changes"). An
// agent that lags behind the committed plan still has steps planned on the
// old map; the first that would take its disk onto a newly closed cell is
// cut, with every step after it: the agent stops on the last cell centre
// before it and, once there, jumps in plan time over the steps cut (the
// executor then sees them as done and releases whoever waits for them). An
// agent stopped so stands where the plan had it move on, so the committed
// steps of others that come within reach of that spot after it was to leave
// are cut too, until no cut spot is in anyone's way. The window planned next
// starts from the spots.
#include <algorithm>

#include "run_loop.hpp"
#include "taut/core/geometry.hpp"

namespace taut {

namespace {

// Does the disk of radius r moving along the piece come onto a closed cell?
bool onto(const std::vector<Waypoint>& piece, double r, const std::vector<std::uint8_t>& closed, const Grid& g) {
  for (std::size_t k = 0; k + 1 < piece.size() || k == 0; ++k) {
    const Vec2 a = piece[k].pos(), b = piece[std::min(k + 1, piece.size() - 1)].pos();
    const int x0 = int(std::floor(std::min(a.x(), b.x()) - r + 0.5)), x1 = int(std::ceil(std::max(a.x(), b.x()) + r - 0.5));
    const int y0 = int(std::floor(std::min(a.y(), b.y()) - r + 0.5)), y1 = int(std::ceil(std::max(a.y(), b.y()) + r - 0.5));
    for (int y = std::max(0, y0); y <= std::min(g.height() - 1, y1); ++y)
      for (int x = std::max(0, x0); x <= std::min(g.width() - 1, x1); ++x)
        if (closed[std::size_t(g.id(x, y))] && segment_cell_distance(a, b, x, y) < r - kContactTolerance) return true;
    if (piece.size() < 2) break;
  }
  return false;
}

// Do two pieces (polylines) come within `reach` of each other?
bool pieces_near(const std::vector<Waypoint>& p, const std::vector<Waypoint>& q, double reach) {
  for (std::size_t i = 0; i < std::max<std::size_t>(1, p.size() - 1); ++i)
    for (std::size_t j = 0; j < std::max<std::size_t>(1, q.size() - 1); ++j) {
      const Vec2 a = p[i].pos(), b = p[std::min(i + 1, p.size() - 1)].pos();
      const Vec2 c = q[j].pos(), d = q[std::min(j + 1, q.size() - 1)].pos();
      if (segment_segment_distance(a, b, c, d) < reach + 1e-9) return true;
    }
  return false;
}

bool still(const RunLoop::PlannedStep& p) {
  for (const Waypoint& w : p.piece)
    if (w.x != p.piece.front().x || w.y != p.piece.front().y) return false;
  return true;
}

bool near(const std::vector<Waypoint>& piece, const Vec2& p, double reach) {
  for (std::size_t k = 0; k + 1 < piece.size(); ++k)
    if (point_segment_distance(p, piece[k].pos(), piece[k + 1].pos()) < reach + 1e-9) return true;
  return piece.size() == 1 && (piece[0].pos() - p).norm() < reach + 1e-9;
}

}  // namespace

// Where agent i stands after its first `j` queued steps (exec_ holds where
// it is now), and whether that is a cell centre.
bool RunLoop::stop_point(std::size_t i, std::size_t j, Vec2& at, CellId& cell) const {
  if (j == 0) {
    at = exec_[i].waypoints.back().pos();
    cell = cell_[i];
  } else {
    at = queue_[i][j - 1].piece.back().pos();
    cell = queue_[i][j - 1].cell;
  }
  return (at - cell_centre(grid_, cell)).norm() < 1e-9;
}

void RunLoop::cut_committed(const std::vector<CellId>& newly_closed) {
  if (newly_closed.empty()) return;
  std::vector<std::uint8_t> closed(grid_.size(), 0);
  for (CellId c : newly_closed) closed[std::size_t(c)] = 1;
  // keep[i]: queued steps agent i keeps (all: no cut).
  std::vector<std::size_t> keep(n_);
  for (std::size_t i = 0; i < n_; ++i) keep[i] = queue_[i].size();
  std::vector<std::size_t> work;
  auto cut_before = [&](std::size_t i, std::size_t k) {
    // The last cell centre at or before step k, not before where it is now.
    for (std::size_t j = std::min(k, keep[i]) + 1; j-- > 0;) {
      Vec2 at;
      CellId cell;
      if (!stop_point(i, j, at, cell)) continue;
      // Not right after a planned wait: the executor may run waits at once
      // with the step after them (so the last step kept moves, or none is).
      while (j > 0 && still(queue_[i][j - 1])) --j;
      if (j < keep[i]) {
        keep[i] = j;
        work.push_back(i);
      }
      return;
    }
    ++stats_.cuts_missed;  // on a smoothed segment since the last centre: it runs on
  };
  for (std::size_t i = 0; i < n_; ++i) {
    if (queue_[i].empty()) continue;
    // On a closed cell already: it goes on while it leaves, and is cut
    // before it comes back.
    bool on = onto({exec_[i].waypoints.back()}, radii_[i], closed, grid_);
    for (std::size_t k = 0; k < queue_[i].size(); ++k) {
      if (!on && onto(queue_[i][k].piece, radii_[i], closed, grid_)) {
        cut_before(i, k);
        break;
      }
      on = on && onto({queue_[i][k].piece.back()}, radii_[i], closed, grid_);
    }
  }
  while (!work.empty()) {
    const std::size_t i = work.back();
    work.pop_back();
    Vec2 at;
    CellId cell;
    stop_point(i, keep[i], at, cell);
    const std::int64_t from = progress_[i] + std::int64_t(keep[i]);  // plan time it stops at
    // Steps of others from then on that come within reach of where it
    // stops, or that the executor would move together with a step cut
    // (same plan time, within reach): they would wait for ever.
    for (std::size_t m = 0; m < n_; ++m) {
      if (m == i) continue;
      const double reach = radii_[i] + radii_[m];
      for (std::size_t k = 0; k < keep[m]; ++k) {
        const std::int64_t t = progress_[m] + std::int64_t(k);
        if (t < from) continue;
        const std::int64_t own = t - progress_[i];  // i's step at plan time t
        const bool coupled = own >= 0 && std::size_t(own) < queue_[i].size() &&
                             pieces_near(queue_[m][k].piece, queue_[i][std::size_t(own)].piece, reach);
        if (coupled || near(queue_[m][k].piece, at, reach)) {
          cut_before(m, k);
          break;
        }
      }
    }
  }
  for (std::size_t i = 0; i < n_; ++i) {
    if (keep[i] == queue_[i].size()) continue;
    ++stats_.cut_agents;
    Vec2 at;
    CellId cell;
    stop_point(i, keep[i], at, cell);
    // The errands the cut steps would have reached go back to the pool,
    // before what is left of its task.
    Task redo;
    int tasks = 0;
    for (std::size_t k = keep[i]; k < queue_[i].size(); ++k) {
      const PlannedStep& p = queue_[i][k];
      for (int e = 0; e < p.errands; ++e) redo.errands.push_back(p.cell);
      tasks += p.tasks;
    }
    owed_[i] -= tasks;
    unexecuted_tasks_ -= std::size_t(tasks);
    Task rest;
    if (board_.drop(std::int32_t(i), rest))
      redo.errands.insert(redo.errands.end(), rest.errands.begin(), rest.errands.end());
    if (!redo.errands.empty()) {
      redo.release_step = rest.release_step;
      board_.add(std::move(redo));
    }
    need_assign_ = true;
    queue_[i].resize(keep[i]);
    jump_from_[i] = progress_[i] + std::int64_t(keep[i]);
    jump_to_[i] = plan_time_;
    if (occupant_[pos_[i]] == std::int32_t(i)) occupant_[pos_[i]] = -1;
    pos_[i] = cell;
    occupant_[cell] = std::int32_t(i);
  }
}

// An agent stopped by a cut skips, in plan time, the steps cut.
void RunLoop::skip_cut_steps() {
  for (std::size_t i = 0; i < n_; ++i)
    if (jump_from_[i] >= 0 && progress_[i] == jump_from_[i]) {
      progress_[i] = jump_to_[i];
      jump_from_[i] = -1;
      exec_check_ = true;
    }
}

}  // namespace taut
