#pragma once
// Hand-built raw plans and independent (brute-force) checks for the
// string_pull tests.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <queue>
#include <vector>

#include "taut/core/geometry.hpp"
#include "taut/core/moves.hpp"
#include "taut/core/plan.hpp"
#include "taut/core/problem.hpp"
#include "taut/core/trajectory.hpp"

namespace string_pull_test {

using taut::Cell;
using taut::CellId;
using taut::DiscretePlan;
using taut::Grid;
using taut::Trajectory;
using taut::Vec2;

inline Grid with_blocked(int w, int h, std::initializer_list<Cell> cells) {
  Grid g(w, h);
  for (Cell c : cells) g.set_blocked(c.x, c.y, true);
  return g;
}

// A plan from one cell path per agent; shorter paths wait at their end.
inline DiscretePlan make_plan(const Grid& g, const std::vector<std::vector<Cell>>& paths) {
  std::size_t steps = 0;
  for (const auto& p : paths) steps = std::max(steps, p.size());
  DiscretePlan plan;
  plan.configs.assign(steps, taut::Configuration(paths.size()));
  for (std::size_t i = 0; i < paths.size(); ++i)
    for (std::size_t k = 0; k < steps; ++k) plan.configs[k][i] = g.id(paths[i][std::min(k, paths[i].size() - 1)]);
  plan.reached_goals = true;
  return plan;
}

// Grid walks (one waypoint per step at cell centres) as a plan.
inline DiscretePlan plan_from_walks(const Grid& g, const std::vector<Trajectory>& walks) {
  std::vector<std::vector<Cell>> paths;
  for (const Trajectory& t : walks) {
    std::vector<Cell> p;
    for (const auto& w : t.waypoints) p.push_back({int(std::lround(w.x)), int(std::lround(w.y))});
    paths.push_back(p);
  }
  return make_plan(g, paths);
}

// A shortest grid path (octile costs for 8-connected, unit for 4-connected),
// ties broken by move order; empty if unreachable.
inline std::vector<Cell> shortest_path(const Grid& g, Cell s, Cell t, int connectivity = 8) {
  const double inf = std::numeric_limits<double>::infinity();
  std::vector<double> d(g.size(), inf);
  std::vector<CellId> parent(g.size(), -1);
  using Item = std::pair<double, CellId>;
  std::priority_queue<Item, std::vector<Item>, std::greater<>> open;
  d[g.id(s)] = 0.0;
  open.push({0.0, g.id(s)});
  while (!open.empty()) {
    auto [du, u] = open.top();
    open.pop();
    if (du > d[u]) continue;
    for (std::size_t k = 1; k < (connectivity == 8 ? 9u : 5u); ++k) {
      const auto [dx, dy] = taut::kMoves[k];
      if (!taut::move_allowed(g, g.x_of(u), g.y_of(u), dx, dy)) continue;
      const CellId v = g.id(g.x_of(u) + dx, g.y_of(u) + dy);
      const double dv = du + std::hypot(dx, dy);
      if (dv < d[v] - 1e-12) d[v] = dv, parent[v] = u, open.push({dv, v});
    }
  }
  if (d[g.id(t)] == inf) return {};
  std::vector<Cell> path;
  for (CellId c = g.id(t); c != -1; c = parent[c]) path.push_back(g.cell(c));
  std::reverse(path.begin(), path.end());
  return path;
}

inline taut::Query query_for(const Grid& g, const DiscretePlan& plan, double radius) {
  (void)g;
  taut::Query q;
  for (std::size_t i = 0; i < plan.agents(); ++i) {
    q.agents.push_back({int(i), radius});
    q.starts.push_back(plan.configs.front()[i]);
    q.goals.push_back(plan.configs.back()[i]);
  }
  return q;
}

inline double point_square_distance(const Vec2& p, double cx, double cy, double half) {
  const double dx = std::max(std::abs(p.x() - cx) - half, 0.0);
  const double dy = std::max(std::abs(p.y() - cy) - half, 0.0);
  return std::hypot(dx, dy);
}

// Every piece keeps the disk off blocked cells and inside the map: by the
// framework's segment_clearance and by dense samples against every blocked
// (or outside) cell near each sample.
inline void expect_disk_clear(const Grid& g, const Trajectory& t, double r) {
  const auto& w = t.waypoints;
  for (std::size_t k = 0; k + 1 < w.size(); ++k) {
    const Vec2 a = w[k].pos(), b = w[k + 1].pos();
    EXPECT_GE(taut::segment_clearance(g, a, b, r), 0.0)
        << "piece " << k << " (" << a.transpose() << ") -> (" << b.transpose() << ")";
    const int samples = 1 + int(std::ceil((b - a).norm() / 0.004));
    for (int s = 0; s <= samples; ++s) {
      const Vec2 p = a + (double(s) / samples) * (b - a);
      const int cx = int(std::lround(p.x())), cy = int(std::lround(p.y()));
      for (int y = cy - 1; y <= cy + 1; ++y)
        for (int x = cx - 1; x <= cx + 1; ++x)
          if (g.blocked(x, y)) {
            const double d = point_square_distance(p, x, y, 0.5);
            if (d < r - taut::kContactTolerance) {
              ADD_FAILURE() << "disk at (" << p.transpose() << ") overlaps cell (" << x << ", " << y
                            << ") by " << r - d;
              return;
            }
          }
    }
  }
}

// Brute force: Chebyshev distance between the cells of two agents at step s.
inline int chebyshev(const Grid& g, const DiscretePlan& plan, int s, std::size_t i, std::size_t j) {
  const CellId a = plan.configs[s][i], b = plan.configs[s][j];
  return std::max(std::abs(g.x_of(a) - g.x_of(b)), std::abs(g.y_of(a) - g.y_of(b)));
}

inline bool interacting(const Grid& g, const DiscretePlan& plan, int s, std::size_t i, int hops = 2) {
  for (std::size_t j = 0; j < plan.agents(); ++j)
    if (j != i && chebyshev(g, plan, s, i, j) <= hops) return true;
  return false;
}

// Brute force: does a disk of radius r on [a, b] during [s, s + 1] overlap a
// cell within `hops` of another agent at s or s + 1? Cell by cell.
inline bool enters_critical_region(const Grid& g, const DiscretePlan& plan, std::size_t agent, int s,
                                   const Vec2& a, const Vec2& b, double r, int hops = 1) {
  for (int u : {s, std::min(s + 1, plan.steps())})
    for (std::size_t j = 0; j < plan.agents(); ++j) {
      if (j == agent) continue;
      const CellId c = plan.configs[u][j];
      for (int dy = -hops; dy <= hops; ++dy)
        for (int dx = -hops; dx <= hops; ++dx)
          if (taut::segment_cell_distance(a, b, g.x_of(c) + dx, g.y_of(c) + dy) < r - taut::kContactTolerance)
            return true;
    }
  return false;
}

inline int last_move(const DiscretePlan& plan, std::size_t i) {
  for (int k = plan.steps(); k > 0; --k)
    if (plan.configs[k][i] != plan.configs[k - 1][i]) return k;
  return 0;
}

}  // namespace string_pull_test
