// The dependency executor on hand-made committed windows: a convoy in a
// one-wide corridor keeps going ahead of a held robot (only those behind it
// wait), and under random holds the executed motion never overlaps (exact
// validator) and never stops for good.
#include <gtest/gtest.h>

#include <cstdint>
#include <random>
#include <vector>

#include "taut/core/validator.hpp"
#include "taut/runtime/dependency_executor.hpp"

namespace taut {
namespace {

// Agents in a row on a 16 x 3 corridor (row 1 free), agent 0 in front at
// x = front, agent k at front - k, all driving east one cell per step for
// `steps` steps.
struct Convoy {
  Grid grid{16, 3};
  std::vector<Trajectory> plan;
  std::vector<double> radii;
  Convoy(int agents, int front, int steps) {
    for (int x = 0; x < 16; ++x) {
      grid.set_blocked(x, 0, true);
      grid.set_blocked(x, 2, true);
    }
    for (int k = 0; k < agents; ++k) {
      Trajectory t;
      for (int s = 0; s <= steps; ++s) t.waypoints.push_back({double(s), double(front - k + s), 1.0});
      plan.push_back(t);
      radii.push_back(0.35);
    }
  }
};

// Runs the executor over the plan with agents `held_agent` held for the
// first `held_for` wall steps; returns the plan time each agent reached
// after each wall step.
std::vector<std::vector<std::int64_t>> run(Executor& ex, const Convoy& c, int steps, std::int32_t held_agent,
                                           int held_for, int wall_steps) {
  const std::size_t n = c.plan.size();
  ex.start(n);
  ex.commit({&c.grid, 0, steps, &c.plan, &c.radii});
  std::vector<std::int64_t> progress(n, 0);
  std::vector<std::uint8_t> held(n, 0), go;
  std::vector<std::vector<std::int64_t>> out;
  for (int s = 0; s < wall_steps; ++s) {
    held.assign(n, 0);
    if (s < held_for) held[std::size_t(held_agent)] = 1;
    ex.advance(s, progress, held, go);
    for (std::size_t i = 0; i < n; ++i) progress[i] = std::min<std::int64_t>(steps, progress[i] + go[i]);
    out.push_back(progress);
  }
  return out;
}

TEST(DependencyExecutor, ConvoyAheadOfAHeldTailKeepsGoing) {
  const Convoy c(4, 4, 8);
  DependencyExecutor ex;
  const auto p = run(ex, c, 8, 3, 6, 6);
  // Agents 0..2 drive on as planned; the tail holds.
  for (int s = 0; s < 6; ++s) {
    for (std::size_t i = 0; i < 3; ++i) EXPECT_EQ(p[std::size_t(s)][i], s + 1) << "agent " << i << " wall step " << s;
    EXPECT_EQ(p[std::size_t(s)][3], 0) << "wall step " << s;
  }
}

TEST(DependencyExecutor, OnlyThoseBehindAHeldRobotWait) {
  const Convoy c(4, 4, 8);
  DependencyExecutor ex;
  const auto p = run(ex, c, 8, 1, 3, 8);
  for (int s = 0; s < 3; ++s) {
    EXPECT_EQ(p[std::size_t(s)][0], s + 1) << "the leader is not behind anyone held";
    EXPECT_EQ(p[std::size_t(s)][1], 0);
    EXPECT_EQ(p[std::size_t(s)][2], 0) << "it would drive into the held robot";
    EXPECT_EQ(p[std::size_t(s)][3], 0);
  }
  // Released, the three go on together, three steps behind the plan.
  for (int s = 3; s < 8; ++s)
    for (std::size_t i = 1; i < 4; ++i) EXPECT_EQ(p[std::size_t(s)][i], s - 2) << "agent " << i;
}

// The executed trajectories of a random run: each wall step every agent
// either holds or takes its next planned unit step.
TEST(DependencyExecutor, RandomHoldsOnCrossingConvoysNeverOverlapOrStop) {
  // A 9 x 7 open floor: a convoy of three driving east on row 3 over the
  // crossing with column 4, then one of three driving south on column 4
  // through it, and a robot on diagonals through row 3 behind the first.
  Grid grid(9, 7);
  auto line = [](std::vector<Vec2> cells, int start) {
    Trajectory t;
    for (int s = 0; s < start; ++s) t.waypoints.push_back({double(s), cells.front().x(), cells.front().y()});
    for (std::size_t k = 0; k < cells.size(); ++k)
      t.waypoints.push_back({double(start + int(k)), cells[k].x(), cells[k].y()});
    return t;
  };
  auto east = [](int x0) {
    std::vector<Vec2> c;
    for (int x = x0; x <= x0 + 5; ++x) c.push_back({double(x), 3.0});
    return c;
  };
  auto south = [](int y0) {
    std::vector<Vec2> c;
    for (int y = y0; y <= y0 + 3; ++y) c.push_back({4.0, double(y)});
    return c;
  };
  std::vector<Trajectory> plan = {line(east(2), 0),  line(east(1), 0),  line(east(0), 0),
                                  line(south(2), 7), line(south(1), 7), line(south(0), 7),
                                  line({{0, 6}, {1, 5}, {2, 4}, {3, 3}, {2, 2}, {1, 1}, {0, 0}}, 3)};
  // Every agent ends at the plan's last step.
  int steps = 0;
  for (const Trajectory& t : plan) steps = std::max(steps, int(t.waypoints.back().t));
  for (Trajectory& t : plan)
    if (t.waypoints.back().t < steps) t.waypoints.push_back({double(steps), t.waypoints.back().x, t.waypoints.back().y});
  const std::vector<double> radii(plan.size(), 0.35);
  ASSERT_TRUE(validate(grid, plan, radii).ok()) << "the plan itself must be valid";

  const std::size_t n = plan.size();
  for (std::uint64_t seed = 0; seed < 300; ++seed) {
    std::mt19937_64 rng(seed);
    DependencyExecutor ex;
    ex.start(n);
    ex.commit({&grid, 0, steps, &plan, &radii});
    std::vector<std::int64_t> progress(n, 0);
    std::vector<std::int64_t> until(n, 0);
    std::vector<std::uint8_t> held(n, 0), go;
    std::vector<Trajectory> executed(n);
    for (std::size_t i = 0; i < n; ++i) executed[i].waypoints = {plan[i].waypoints.front()};
    std::int64_t wall = 0;
    while (wall < 2000) {
      bool left = false;
      for (std::size_t i = 0; i < n; ++i) left |= progress[i] < steps;
      if (!left) break;
      for (std::size_t i = 0; i < n; ++i) {
        if (until[i] <= wall && std::uniform_real_distribution<double>(0, 1)(rng) < 0.15)
          until[i] = wall + 1 + std::int64_t(rng() % 4);
        held[i] = until[i] > wall;
      }
      ex.advance(wall, progress, held, go);
      for (std::size_t i = 0; i < n; ++i) {
        ASSERT_FALSE(held[i] && go[i]) << "seed " << seed;
        progress[i] += go[i];
        ASSERT_LE(progress[i], steps);
        const Vec2 at = plan[i].at(double(progress[i]));
        // Catching up runs planned waits at once: only the last step moves.
        executed[i].waypoints.push_back({double(wall + 1), at.x(), at.y()});
      }
      ++wall;
    }
    ASSERT_LT(wall, 2000) << "seed " << seed << ": the fleet stopped";
    const ValidationReport v = validate(grid, executed, radii);
    ASSERT_TRUE(v.ok()) << "seed " << seed << ": agents " << (v.conflicts.empty() ? -1 : v.conflicts[0].a) << " and "
                        << (v.conflicts.empty() ? -1 : v.conflicts[0].b);
  }
}

}  // namespace
}  // namespace taut
