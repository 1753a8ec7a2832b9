// The disk-safe move rule: the move table against an independent sampled
// distance, and the two 8-connected cases vertex/swap checks miss.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "move_table.hpp"
#include "pibt8.hpp"
#include "pibt8_test_util.hpp"
#include "taut/core/moves.hpp"

namespace {

using namespace pibt8_test;
using taut::pibt8::move_index;
using taut::pibt8::MoveTable;

// Minimum centre distance by dense sampling of the two straight moves.
double sampled_min_distance(int dx, int dy, int mi, int mj) {
  double best = 1e9;
  const int n = 4000;
  for (int s = 0; s <= n; ++s) {
    const double t = double(s) / n;
    const double ix = t * taut::kMoves[mi].dx, iy = t * taut::kMoves[mi].dy;
    const double jx = dx + t * taut::kMoves[mj].dx, jy = dy + t * taut::kMoves[mj].dy;
    best = std::min(best, std::hypot(jx - ix, jy - iy));
  }
  return best;
}

TEST(Pibt8MoveTable, MatchesSampledDistancesForEveryOffsetAndMovePair) {
  const double radii[] = {0.2, 0.35, 0.45, 0.49};
  std::vector<MoveTable> tables;
  for (double r : radii) tables.emplace_back(2 * r);
  for (int dy = -2; dy <= 2; ++dy)
    for (int dx = -2; dx <= 2; ++dx) {
      if (dx == 0 && dy == 0) continue;
      for (int mi = 0; mi < 9; ++mi)
        for (int mj = 0; mj < 9; ++mj) {
          const double exact = MoveTable::min_distance(dx, dy, mi, mj);
          const double sampled = sampled_min_distance(dx, dy, mi, mj);
          ASSERT_LE(exact, sampled + 1e-12);
          ASSERT_NEAR(exact, sampled, 1e-3);
          for (std::size_t k = 0; k < tables.size(); ++k) {
            const bool hit = exact < 2 * radii[k] - taut::kContactTolerance;
            ASSERT_EQ(tables[k].collide(MoveTable::offset_index(dx, dy), mi, mj), hit)
                << "r=" << radii[k] << " offset (" << dx << "," << dy << ") moves " << mi << ","
                << mj;
          }
        }
    }
}

TEST(Pibt8MoveTable, AgentsThreeCellsApartNeverCollide) {
  // Why a 5x5 neighbourhood is enough: from Chebyshev distance 3 the centres
  // stay at least 1 apart during one step, more than 2r for any r < 0.5.
  for (int d = -3; d <= 3; ++d)
    for (auto [dx, dy] : {std::pair{3, d}, std::pair{-3, d}, std::pair{d, 3}, std::pair{d, -3}})
      for (int mi = 0; mi < 9; ++mi)
        for (int mj = 0; mj < 9; ++mj)
          EXPECT_GE(MoveTable::min_distance(dx, dy, mi, mj), 1.0 - 1e-12);
}

TEST(Pibt8MoveTable, FlagsTheCasesVertexAndSwapChecksMiss) {
  const int diag_down_right = move_index(1, 1), diag_down_left = move_index(-1, 1);
  const int up = move_index(0, -1), right = move_index(1, 0);
  // Crossing diagonals in a 2x2 block: i at (0,0) -> (1,1), j at (1,0) -> (0,1).
  EXPECT_NEAR(MoveTable::min_distance(1, 0, diag_down_right, diag_down_left), 0.0, 1e-12);
  // Diagonal i (0,0) -> (1,1), orthogonal j (0,1) -> (0,0) into the vacated cell.
  EXPECT_NEAR(MoveTable::min_distance(0, 1, diag_down_right, up), std::sqrt(0.2), 1e-12);
  for (double radius : {0.35, 0.45}) {
    const MoveTable t(2 * radius);
    EXPECT_TRUE(t.collide(MoveTable::offset_index(1, 0), diag_down_right, diag_down_left));
    EXPECT_TRUE(t.collide(MoveTable::offset_index(0, 1), diag_down_right, up));
    // Neither pair is a vertex or a swap conflict: targets differ and no one
    // moves into the other's cell while the other moves into its own.
    // Side by side in parallel stays 1 apart: safe.
    EXPECT_FALSE(t.collide(MoveTable::offset_index(1, 0), diag_down_right, diag_down_right));
    EXPECT_FALSE(t.collide(MoveTable::offset_index(0, 1), right, right));
  }
  // A diagonal passes a standing agent on its corner cell at sqrt(0.5):
  // fine for r = 0.35, a collision for r = 0.45.
  const int stay = 0;
  EXPECT_FALSE(MoveTable(0.70).collide(MoveTable::offset_index(1, 0), diag_down_right, stay));
  EXPECT_TRUE(MoveTable(0.90).collide(MoveTable::offset_index(1, 0), diag_down_right, stay));
  // Following into a cell its holder leaves sideways: centres pass at
  // sqrt(0.5), so for r = 0.45 a push chain cannot turn.
  EXPECT_NEAR(MoveTable::min_distance(1, 0, right, up), std::sqrt(0.5), 1e-12);
  EXPECT_FALSE(MoveTable(0.70).collide(MoveTable::offset_index(1, 0), right, up));
  EXPECT_TRUE(MoveTable(0.90).collide(MoveTable::offset_index(1, 0), right, up));
}

struct HandCase {
  const char* name;
  std::vector<std::string> rows;
  std::vector<std::pair<taut::Cell, taut::Cell>> agents;
};

// Non-square open maps in which both agents' best first moves form the pair.
const HandCase kCrossing{
    "crossing diagonals", {"......", "......", "......"}, {{{1, 0}, {2, 1}}, {{2, 0}, {1, 1}}}};
const HandCase kFollower{"diagonal with orthogonal follower",
                         {".....", ".....", ".....", "....."},
                         {{{1, 1}, {2, 2}}, {{1, 2}, {1, 1}}}};

taut::DiscretePlan plan_hand_case(const HandCase& c, double radius, bool disk_rule) {
  const taut::Grid grid = grid_from_rows(c.rows);
  const taut::Query q = query_of(grid, c.agents, radius);
  taut::pibt8::Pibt8Options opt;
  opt.disk_rule = disk_rule;
  taut::pibt8::Pibt8Generator gen(opt);
  taut::DiscretePlan plan;
  taut::Stats stats;
  EXPECT_TRUE(gen.generate({grid, q}, plan, taut::Deadline::never(), stats).ok());
  return plan;
}

class Pibt8DiskRules : public ::testing::TestWithParam<const HandCase*> {};

TEST_P(Pibt8DiskRules, WithoutTheRuleTheFirstStepCollides) {
  const HandCase& c = *GetParam();
  const taut::Grid grid = grid_from_rows(c.rows);
  for (double radius : {0.35, 0.45}) {
    const taut::Query q = query_of(grid, c.agents, radius);
    const taut::DiscretePlan plan = plan_hand_case(c, radius, false);
    ASSERT_GE(plan.steps(), 1);
    // Both agents took their direct first move, legal for vertex/swap checks.
    EXPECT_EQ(plan.configs[1], q.goals) << c.name;
    const taut::ValidationReport report = validate_plan(grid, q, plan);
    ASSERT_EQ(report.conflicts.size(), 1u) << c.name;
    EXPECT_LT(report.conflicts[0].first_contact, 1.0);
  }
}

TEST_P(Pibt8DiskRules, WithTheRuleThePlanIsCollisionFree) {
  const HandCase& c = *GetParam();
  const taut::Grid grid = grid_from_rows(c.rows);
  for (double radius : {0.35, 0.45}) {
    const taut::Query q = query_of(grid, c.agents, radius);
    const taut::DiscretePlan plan = plan_hand_case(c, radius, true);
    expect_valid_plan(grid, q, plan, 8);
    // The pair was refused: the agents did not both arrive in one step.
    EXPECT_GT(plan.steps(), 1) << c.name;
  }
}

INSTANTIATE_TEST_SUITE_P(HandBuilt, Pibt8DiskRules, ::testing::Values(&kCrossing, &kFollower),
                         [](const auto& info) {
                           return std::string(info.param == &kCrossing ? "CrossingDiagonals"
                                                                       : "DiagonalFollower");
                         });

// A (far from its goal, so first) wants the cell of B, whose goal is the
// cell above. B turning up while A follows would bring them within 0.707:
// fine at r = 0.35, a collision at r = 0.45, where A waits a step instead.
TEST(Pibt8DiskRule, ThePusherWaitsWhileThePushedAgentTurns) {
  const taut::Grid grid = grid_from_rows({".......", ".......", ".......", "......."});
  const taut::Cell a_start{1, 1}, a_goal{5, 1}, b_start{2, 1}, b_goal{2, 0};
  auto first_step = [&](double radius, bool waiting) {
    const taut::Query q = query_of(grid, {{a_start, a_goal}, {b_start, b_goal}}, radius);
    taut::pibt8::Pibt8Options opt;
    opt.connectivity = 4;  // no diagonal escape for B
    opt.waiting = waiting;
    taut::pibt8::Pibt8Generator gen(opt);
    taut::DiscretePlan plan;
    taut::Stats stats;
    EXPECT_TRUE(gen.generate({grid, q}, plan, taut::Deadline::never(), stats).ok());
    expect_valid_plan(grid, q, plan, 4);
    return plan.configs.at(1);
  };
  // r = 0.35: B turns and A follows at once.
  EXPECT_EQ(first_step(0.35, true), (taut::Configuration{grid.id(b_start), grid.id(b_goal)}));
  // r = 0.45: A waits, B turns.
  EXPECT_EQ(first_step(0.45, true), (taut::Configuration{grid.id(a_start), grid.id(b_goal)}));
  // Without waiting B can only be pushed straight on, away from its goal.
  EXPECT_EQ(first_step(0.45, false), (taut::Configuration{grid.id(b_start), grid.id(3, 1)}));
}

}  // namespace
