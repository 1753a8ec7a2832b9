#pragma once
// Shared helpers of the pibt8 tests: maps from text, queries by hand, and the
// full check of a raw plan (legal moves, goals, validator).
#include <gtest/gtest.h>

#include <cstdint>
#include <functional>
#include <queue>
#include <string>
#include <vector>

#include "taut/core/moves.hpp"
#include "taut/core/plan.hpp"
#include "taut/core/problem.hpp"
#include "taut/core/validator.hpp"
#include "taut/io/movingai.hpp"

namespace pibt8_test {

inline std::string map_path(const std::string& name) {
  return std::string(TAUT_SOURCE_DIR) + "/maps/" + name;
}

// Rows of '.' (free) and '@' (blocked); row 0 is y = 0.
inline taut::Grid grid_from_rows(const std::vector<std::string>& rows) {
  taut::Grid g(static_cast<int>(rows.front().size()), static_cast<int>(rows.size()));
  for (int y = 0; y < g.height(); ++y)
    for (int x = 0; x < g.width(); ++x) g.set_blocked(x, y, rows[y][x] != '.');
  return g;
}

// Agents with ids 0..n-1 from (start, goal) cells.
inline taut::Query query_of(const taut::Grid& g,
                            const std::vector<std::pair<taut::Cell, taut::Cell>>& sg,
                            double radius) {
  taut::Query q;
  for (std::size_t i = 0; i < sg.size(); ++i) {
    q.agents.push_back({static_cast<int>(i), radius});
    q.starts.push_back(g.id(sg[i].first));
    q.goals.push_back(g.id(sg[i].second));
  }
  return q;
}

// Textbook integer Dijkstra to `goal` with a binary heap: orthogonal moves
// 29, diagonal 41, over the moves legal(x, y, dx, dy) allows (followed
// backwards, so directed moves are fine); unreached cells get `unreachable`.
template <class Legal>
std::vector<std::uint32_t> integer_distances_to(const taut::Grid& g, taut::CellId goal,
                                                std::uint32_t unreachable, Legal legal) {
  std::vector<std::uint32_t> d(g.size(), unreachable);
  using Item = std::pair<std::uint32_t, taut::CellId>;
  std::priority_queue<Item, std::vector<Item>, std::greater<>> open;
  d[goal] = 0;
  open.push({0, goal});
  while (!open.empty()) {
    const auto [dc, c] = open.top();
    open.pop();
    if (dc > d[c]) continue;
    for (int m = 1; m < 9; ++m) {
      const auto [dx, dy] = taut::kMoves[m];
      const int px = g.x_of(c) - dx, py = g.y_of(c) - dy;  // p moves by (dx, dy) into c
      if (g.blocked(px, py) || !legal(px, py, dx, dy)) continue;
      const taut::CellId p = g.id(px, py);
      const std::uint32_t nd = dc + (dx != 0 && dy != 0 ? 41u : 29u);
      if (nd < d[p]) {
        d[p] = nd;
        open.push({nd, p});
      }
    }
  }
  return d;
}

inline taut::ValidationReport validate_plan(const taut::Grid& g, const taut::Query& q,
                                            const taut::DiscretePlan& plan) {
  std::vector<double> radii;
  for (const auto& a : q.agents) radii.push_back(a.radius);
  return taut::validate(g, taut::to_trajectories(g, plan), radii);
}

// The objective LaCAM* minimises, from the plan alone: agents resting at
// their goal cost nothing, others 29 per orthogonal move or wait, 41 per
// diagonal.
inline std::int64_t plan_cost(const taut::Grid& g, const taut::Query& q,
                              const taut::DiscretePlan& p) {
  std::int64_t cost = 0;
  for (int k = 1; k <= p.steps(); ++k)
    for (std::size_t i = 0; i < q.size(); ++i) {
      const taut::CellId a = p.configs[k - 1][i], b = p.configs[k][i];
      if (a == q.goals[i] && b == q.goals[i]) continue;
      const bool diagonal = g.x_of(a) != g.x_of(b) && g.y_of(a) != g.y_of(b);
      cost += diagonal ? 41 : 29;
    }
  return cost;
}

// Sum over agents of the step of their last arrival at the goal.
inline std::int64_t plan_sum_of_costs(const taut::Query& q, const taut::DiscretePlan& p) {
  std::int64_t soc = 0;
  for (std::size_t i = 0; i < q.size(); ++i) {
    int t = p.steps();
    while (t > 0 && p.configs[t - 1][i] == q.goals[i]) --t;
    soc += t;
  }
  return soc;
}

struct MoveCounts {
  long orthogonal = 0;
  long diagonal = 0;
  long stays = 0;
};

// Every step is a legal move (no corner cutting; orthogonal only when
// connectivity is 4), starts first, all goals reached, and the validator
// finds no collision and no obstacle hit at the query's radii.
inline MoveCounts expect_valid_plan(const taut::Grid& g, const taut::Query& q,
                                    const taut::DiscretePlan& plan, int connectivity,
                                    bool require_goals = true) {
  MoveCounts counts;
  EXPECT_FALSE(plan.configs.empty());
  if (plan.configs.empty()) return counts;
  EXPECT_EQ(plan.configs.front(), q.starts);
  if (require_goals) {
    EXPECT_TRUE(plan.reached_goals);
    EXPECT_EQ(plan.configs.back(), q.goals);
  }
  int illegal = 0;
  for (int k = 1; k <= plan.steps(); ++k) {
    EXPECT_EQ(plan.configs[k].size(), q.size());
    for (std::size_t i = 0; i < q.size(); ++i) {
      const taut::CellId a = plan.configs[k - 1][i], b = plan.configs[k][i];
      if (!taut::adjacent_or_same(g, a, b, connectivity)) {
        if (++illegal <= 5)
          ADD_FAILURE() << "agent " << i << " step " << k << ": (" << g.x_of(a) << ", " << g.y_of(a)
                        << ") -> (" << g.x_of(b) << ", " << g.y_of(b) << ") is not a legal "
                        << connectivity << "-connected move";
        continue;
      }
      const int dx = g.x_of(b) - g.x_of(a), dy = g.y_of(b) - g.y_of(a);
      if (dx == 0 && dy == 0)
        ++counts.stays;
      else if (dx != 0 && dy != 0)
        ++counts.diagonal;
      else
        ++counts.orthogonal;
    }
  }
  EXPECT_EQ(illegal, 0);
  if (connectivity == 4) EXPECT_EQ(counts.diagonal, 0);
  const taut::ValidationReport report = validate_plan(g, q, plan);
  EXPECT_TRUE(report.conflicts.empty())
      << report.conflicts.size() << " colliding pairs, first "
      << (report.conflicts.empty() ? 0 : report.conflicts[0].a) << "/"
      << (report.conflicts.empty() ? 0 : report.conflicts[0].b)
      << " at t=" << (report.conflicts.empty() ? 0.0 : report.conflicts[0].first_contact);
  EXPECT_TRUE(report.obstacles.empty()) << report.obstacles.size() << " obstacle hits";
  EXPECT_TRUE(report.malformed.empty());
  return counts;
}

}  // namespace pibt8_test
