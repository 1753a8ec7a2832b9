// candidate_order = "straight" (PibtOptions::straight): among the shortest
// grid paths an agent takes its diagonals along the way, not first (nearer
// the straight line to its goal), and plans stay legal, collision-free and
// complete, with one-way corridors too.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "pibt8.hpp"
#include "pibt8_test_util.hpp"
#include "taut/io/instance.hpp"
#include "taut/io/movingai.hpp"

namespace {

using namespace pibt8_test;
using taut::pibt8::Pibt8Generator;
using taut::pibt8::Pibt8Options;

// Farthest distance of the agent's cells from the segment start -> goal, and
// the path's length in cells (diagonals sqrt 2).
struct PathShape {
  double deviation = 0.0;
  double length = 0.0;
};
PathShape shape(const taut::Grid& g, const taut::DiscretePlan& plan, int agent) {
  PathShape s;
  const taut::CellId a = plan.configs.front()[agent], b = plan.configs.back()[agent];
  const double ax = g.x_of(a), ay = g.y_of(a), dx = g.x_of(b) - ax, dy = g.y_of(b) - ay;
  const double norm = std::hypot(dx, dy);
  for (std::size_t k = 0; k < plan.configs.size(); ++k) {
    const taut::CellId c = plan.configs[k][agent];
    const double px = g.x_of(c) - ax, py = g.y_of(c) - ay;
    s.deviation = std::max(s.deviation, std::abs(px * dy - py * dx) / norm);
    if (k > 0) {
      const taut::CellId p = plan.configs[k - 1][agent];
      s.length += std::hypot(g.x_of(c) - g.x_of(p), g.y_of(c) - g.y_of(p));
    }
  }
  return s;
}

taut::DiscretePlan plan_with(const taut::Grid& g, const taut::Query& q, bool straight, int connectivity = 8) {
  Pibt8Options opt;
  opt.straight = straight;
  opt.connectivity = connectivity;
  taut::DiscretePlan plan;
  taut::Stats stats;
  const taut::Status st = Pibt8Generator(opt).generate({g, q}, plan, taut::Deadline::never(), stats);
  EXPECT_TRUE(st.ok()) << st.describe();
  return plan;
}

// An open 17 x 7 map: from (1, 1) to (13, 5) every shortest grid path has 4
// diagonal and 8 orthogonal moves. PIBT's order by distance takes the
// diagonals first, 2.5 cells off the line; the straight order (greedy on
// the Euclidean detour) goes straight until a diagonal heads closer to the
// goal, 1.3 cells off.
TEST(Pibt8StraightOrder, AloneTakesTheShortestGridPathNearestTheLine) {
  const taut::Grid g = grid_from_rows(std::vector<std::string>(7, std::string(17, '.')));
  const taut::Query q = query_of(g, {{{1, 1}, {13, 5}}}, 0.35);
  const double shortest = 8.0 + 4.0 * std::sqrt(2.0);
  const PathShape by_distance = shape(g, plan_with(g, q, false), 0);
  const PathShape straight = shape(g, plan_with(g, q, true), 0);
  EXPECT_NEAR(by_distance.length, shortest, 1e-9);
  EXPECT_NEAR(straight.length, shortest, 1e-9);
  EXPECT_GT(by_distance.deviation, 2.0);
  EXPECT_LT(straight.deviation, 1.5);
}

// Round an obstacle the straight order still takes a shortest path: the
// distance decides first, the line only among equals.
TEST(Pibt8StraightOrder, KeepsToShortestPathsRoundObstacles) {
  const taut::Grid g = grid_from_rows({"..........",  //
                                       "..........",  //
                                       "....@@....",  //
                                       "....@@....",  //
                                       "....@@....",  //
                                       ".........."});
  const taut::Query q = query_of(g, {{{1, 3}, {8, 3}}}, 0.35);
  const PathShape by_distance = shape(g, plan_with(g, q, false), 0);
  const PathShape straight = shape(g, plan_with(g, q, true), 0);
  EXPECT_NEAR(straight.length, by_distance.length, 1e-9);
}

TEST(Pibt8StraightOrder, PlansAreLegalCollisionFreeAndComplete) {
  for (const char* name : {"warehouse-20-40-10-2-1", "random-32-32-20"}) {
    const taut::Grid g = taut::read_movingai_map(map_path(std::string(name) + ".map"));
    const std::string scen = map_path(std::string(name) + (name[0] == 'w' ? "-random-3.scen" : "-random-1.scen"));
    for (int connectivity : {8, 4}) {
      const taut::Query q = taut::query_from_scenario(g, taut::read_scenario(scen), 200, 0.35);
      const taut::DiscretePlan plan = plan_with(g, q, true, connectivity);
      expect_valid_plan(g, q, plan, connectivity);
    }
  }
}

// Guide paths rank windowed candidates by their own heuristic: the order is
// then PIBT's, whatever candidate_order says.
TEST(Pibt8StraightOrder, GuidePathsTakePrecedence) {
  const taut::Grid g = taut::read_movingai_map(map_path("warehouse-20-40-10-2-1.map"));
  taut::Query q = taut::random_query(g, 150, 0.35, 3, 8);
  q.horizon = 8;
  std::vector<taut::DiscretePlan> plans;
  for (bool straight : {false, true}) {
    Pibt8Options opt;
    opt.guidance = true;
    opt.straight = straight;
    opt.search = taut::pibt8::Search::None;
    taut::DiscretePlan plan;
    taut::Stats stats;
    ASSERT_TRUE(Pibt8Generator(opt).generate({g, q}, plan, taut::Deadline::never(), stats).ok());
    plans.push_back(plan);
  }
  EXPECT_EQ(plans[0].configs, plans[1].configs);
  // Without guide paths the same windows differ.
  Pibt8Options opt;
  opt.straight = true;
  opt.search = taut::pibt8::Search::None;
  taut::DiscretePlan plan;
  taut::Stats stats;
  ASSERT_TRUE(Pibt8Generator(opt).generate({g, q}, plan, taut::Deadline::never(), stats).ok());
  opt.straight = false;
  taut::DiscretePlan by_distance;
  ASSERT_TRUE(Pibt8Generator(opt).generate({g, q}, by_distance, taut::Deadline::never(), stats).ok());
  EXPECT_NE(plan.configs, by_distance.configs);
}

TEST(Pibt8StraightOrder, IsReadFromTheConfig) {
  Pibt8Generator gen;
  ASSERT_TRUE(gen.configure(taut::Params::from_toml("candidate_order = \"straight\"")).ok());
  EXPECT_TRUE(gen.options().straight);
  ASSERT_TRUE(gen.configure(taut::Params::from_toml("candidate_order = \"distance\"")).ok());
  EXPECT_FALSE(gen.options().straight);
  try {
    gen.configure(taut::Params::from_toml("candidate_order = \"line\""));
    ADD_FAILURE() << "no error";
  } catch (const taut::Error& e) {
    EXPECT_EQ(e.code(), taut::Code::ConfigError) << e.what();
    EXPECT_NE(std::string(e.what()).find("candidate_order"), std::string::npos) << e.what();
  }
}

}  // namespace
