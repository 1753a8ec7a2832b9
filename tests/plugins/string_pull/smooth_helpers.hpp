#pragma once
// Running the smoother on a hand-built plan, and checks every output must
// pass, shared by the string_pull tests.
#include <gtest/gtest.h>

#include <cmath>

#include "plan_builders.hpp"
#include "string_pull.hpp"

namespace string_pull_test {

using taut::string_pull::StringPullOptions;
using taut::string_pull::StringPullSmoother;

struct Smoothed {
  taut::Status status;
  std::vector<Trajectory> trajectories;
  taut::Stats stats;
};

inline Smoothed smooth(const Grid& g, const DiscretePlan& plan, double r, StringPullOptions options = {}) {
  const taut::Query q = query_for(g, plan, r);
  StringPullSmoother smoother(options);
  Smoothed out;
  out.trajectories = taut::to_trajectories(g, plan);
  out.status = smoother.smooth({g, q}, plan, out.trajectories, out.stats, taut::Deadline::never());
  EXPECT_TRUE(out.status.ok()) << out.status.describe();
  return out;
}

inline StringPullOptions plain() {
  StringPullOptions o;
  o.critical_regions = false;
  return o;
}

// 9 x 5: a wall hanging from the top border in column 3 and a pillar at (6, 3).
inline Grid wall_and_pillar() { return with_blocked(9, 5, {{3, 0}, {3, 1}, {3, 2}, {6, 3}}); }

inline int step_of(const taut::Waypoint& w) { return static_cast<int>(std::lround(w.t)); }

// Every waypoint is a raw cell at its raw (integer) time; times increase;
// the first is the start at 0, the last the final cell at the last move.
inline void expect_waypoints_on_the_raw_plan(const Grid& g, const DiscretePlan& plan, std::size_t i,
                                             const Trajectory& t) {
  ASSERT_FALSE(t.empty());
  for (std::size_t k = 0; k < t.waypoints.size(); ++k) {
    const auto& w = t.waypoints[k];
    const int s = step_of(w);
    ASSERT_EQ(w.t, double(s));
    ASSERT_LE(s, plan.steps());
    EXPECT_EQ(w.pos(), taut::cell_centre(g, plan.configs[s][i])) << "agent " << i << " step " << s;
    if (k > 0) {
      EXPECT_GT(w.t, t.waypoints[k - 1].t);
    }
  }
  EXPECT_EQ(step_of(t.waypoints.front()), 0);
  EXPECT_EQ(step_of(t.waypoints.back()), last_move(plan, i));
}

}  // namespace string_pull_test
