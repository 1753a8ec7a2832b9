// One-way corridors (grid_moves.hpp): the moves dropped are exactly those
// against a one-wide corridor's band, the distance tables follow the directed
// moves exactly, a map the lanes cut is refused, and plans never move
// against a lane. The lane rule is restated here from the grid alone.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "distance_table.hpp"
#include "grid_moves.hpp"
#include "pibt8.hpp"
#include "pibt8_test_util.hpp"
#include "taut/io/instance.hpp"

namespace {

using namespace pibt8_test;
using taut::CellId;
using taut::pibt8::DistanceTable;
using taut::pibt8::DistanceTableBuilder;
using taut::pibt8::GridMoves;
using taut::Lanes;

const taut::Grid& warehouse() {  // 321 x 123, one-wide aisles
  static const taut::Grid g = taut::read_movingai_map(map_path("warehouse-20-40-10-2-1.map"));
  return g;
}

// True iff the orthogonal move (dx, dy) from (x, y) runs along a one-wide
// corridor (at either end) against its band.
// (Lanes' directions by row and column are checked on their own below.)
bool against_band(const taut::Grid& g, const Lanes& lanes, int x, int y, int dx, int dy) {
  if (dx != 0 && dy != 0) return false;
  if (dy == 0) {
    const auto corridor = [&](int cx) { return g.blocked(cx, y - 1) && g.blocked(cx, y + 1); };
    return (corridor(x) || corridor(x + dx)) && (dx > 0) != lanes.eastbound(y);
  }
  const auto corridor = [&](int cy) { return g.blocked(x - 1, cy) && g.blocked(x + 1, cy); };
  return (corridor(y) || corridor(y + dy)) && (dy > 0) != lanes.southbound(x);
}

// Lanes that alternate corridor by corridor, fitted to g.
Lanes alternating(const taut::Grid& g) {
  Lanes lanes{Lanes::kAlternate, Lanes::kAlternate};
  lanes.fit(g);
  return lanes;
}

bool legal(const taut::Grid& g, const Lanes& lanes, int connectivity, int x, int y, int dx, int dy) {
  if (connectivity == 4 && dx != 0 && dy != 0) return false;
  return taut::move_allowed(g, x, y, dx, dy) && !against_band(g, lanes, x, y, dx, dy);
}

// Integer Dijkstra to `goal` over the directed moves.
std::vector<std::uint32_t> directed_distances(const taut::Grid& g, const Lanes& lanes, int connectivity,
                                              CellId goal) {
  return integer_distances_to(g, goal, DistanceTable::kUnreachable, [&](int x, int y, int dx, int dy) {
    return legal(g, lanes, connectivity, x, y, dx, dy);
  });
}

TEST(Pibt8OneWayCorridors, BandsAndAlternatingCorridorsGiveTheDirections) {
  const taut::Grid& g = warehouse();
  const Lanes bands{3, 11};
  for (int y = 0; y < g.height(); ++y) EXPECT_EQ(bands.eastbound(y), (y / 3) % 2 == 0);
  for (int x = 0; x < g.width(); ++x) EXPECT_EQ(bands.southbound(x), (x / 11) % 2 == 0);
  // Corridor by corridor: the rows holding a one-wide east-west corridor,
  // top to bottom, alternate from eastbound; columns from southbound.
  const Lanes alt = alternating(g);
  std::vector<int> rows, columns;
  for (int y = 0; y < g.height(); ++y)
    for (int x = 0; x + 1 < g.width(); ++x)
      if (g.free(x, y) && g.free(x + 1, y) && g.blocked(x, y - 1) && g.blocked(x, y + 1)) {
        rows.push_back(y);
        break;
      }
  for (int x = 0; x < g.width(); ++x)
    for (int y = 0; y + 1 < g.height(); ++y)
      if (g.free(x, y) && g.free(x, y + 1) && g.blocked(x - 1, y) && g.blocked(x + 1, y)) {
        columns.push_back(x);
        break;
      }
  ASSERT_GT(rows.size(), 30u);
  ASSERT_GT(columns.size(), 10u);
  for (std::size_t k = 0; k < rows.size(); ++k) EXPECT_EQ(alt.eastbound(rows[k]), k % 2 == 0);
  for (std::size_t k = 0; k < columns.size(); ++k)
    EXPECT_EQ(alt.southbound(columns[k]), k % 2 == 0) << "column " << columns[k];
}

TEST(Pibt8OneWayCorridors, TheMovesDroppedAreExactlyThoseAgainstACorridorsBand) {
  const taut::Grid& g = warehouse();
  ASSERT_NE(g.width(), g.height());
  for (const Lanes& lanes : {Lanes{1, 1}, Lanes{3, 11}, alternating(g)})
    for (int connectivity : {8, 4}) {
      const GridMoves moves(g, connectivity, lanes);
      EXPECT_TRUE(moves.directed());
      long dropped = 0;
      for (CellId c = 0; c < CellId(g.size()); ++c) {
        if (!g.free(c)) continue;
        const int x = g.x_of(c), y = g.y_of(c);
        ASSERT_TRUE(moves.mask(c) & 1u);
        for (int m = 1; m < 9; ++m) {
          const auto [dx, dy] = taut::kMoves[m];
          const bool plain = connectivity == 8 || m <= 4 ? taut::move_allowed(g, x, y, dx, dy)
                                                         : false;
          const bool want = legal(g, lanes, connectivity, x, y, dx, dy);
          ASSERT_EQ(bool(moves.mask(c) >> m & 1u), want)
              << "(" << x << ", " << y << ") move " << m << " lanes " << lanes.rows;
          dropped += plain && !want;
          // The reverse mask: the cell one move m away may come in.
          const bool in = !g.blocked(x + dx, y + dy) &&
                          legal(g, lanes, connectivity, x + dx, y + dy, -dx, -dy);
          ASSERT_EQ(bool(moves.reverse_mask(c) >> m & 1u), in);
        }
      }
      EXPECT_GT(dropped, 1000);
    }
  // Without lanes nothing is dropped and the moves are symmetric.
  const GridMoves plain(g, 8);
  EXPECT_FALSE(plain.directed());
  for (CellId c = 0; c < CellId(g.size()); ++c) ASSERT_EQ(plain.mask(c), plain.reverse_mask(c));
}

TEST(Pibt8OneWayCorridors, DistanceTablesFollowTheDirectedMovesExactly) {
  const taut::Grid& g = warehouse();
  const taut::Query q = taut::random_query(g, 6, 0.35, 23, 8);
  for (const Lanes& lanes : {Lanes{1, 1}, Lanes{3, 11}, alternating(g)})
    for (int connectivity : {8, 4}) {
      const GridMoves moves(g, connectivity, lanes);
      ASSERT_EQ(moves.cut_off(), taut::kNoCell);
      DistanceTableBuilder builder;
      for (const CellId goal : q.goals) {
        const DistanceTable t = builder.build(moves, goal);
        const std::vector<std::uint32_t> ref = directed_distances(g, lanes, connectivity, goal);
        const GridMoves undirected(g, connectivity);
        const DistanceTable u = builder.build(undirected, goal);
        long longer = 0;
        for (CellId c = 0; c < CellId(g.size()); ++c) {
          ASSERT_EQ(t.at(c), ref[c]) << "(" << g.x_of(c) << ", " << g.y_of(c) << ")";
          longer += t.at(c) != u.at(c);
        }
        EXPECT_GT(longer, 100);  // the lanes lengthen some ways
      }
    }
}

TEST(Pibt8OneWayCorridors, LanesThatCutTheMapAreRefused) {
  // A one-wide dead end (row 1, x = 1..4) off a 3 x 3 room: whatever its
  // band, the way out or the way in is dropped.
  const taut::Grid g = grid_from_rows({
      "@@@@@...",
      "@.......",
      "@@@@@...",
  });
  const GridMoves moves(g, 8, Lanes{1, 1});
  ASSERT_NE(moves.cut_off(), taut::kNoCell);
  EXPECT_EQ(g.y_of(moves.cut_off()), 1);
  EXPECT_EQ(GridMoves(g, 8).cut_off(), taut::kNoCell);
  // The same with the dead end first in the map (row 0, x = 0..4, eastbound:
  // no way in): the cell named is in the dead end, not in the room.
  const taut::Grid first = grid_from_rows({
      "........",
      "@@@@@...",
      "@@@@@...",
  });
  const CellId cut = GridMoves(first, 8, Lanes{1, 1}).cut_off();
  ASSERT_NE(cut, taut::kNoCell);
  EXPECT_EQ(first.y_of(cut), 0);
  EXPECT_LE(first.x_of(cut), 4);

  taut::pibt8::Pibt8Options opt;
  opt.search = taut::pibt8::Search::None;
  taut::pibt8::Pibt8Generator gen(opt);
  taut::Query q = query_of(g, {{{5, 0}, {7, 2}}}, 0.35);
  q.horizon = 5;
  q.lanes = Lanes{1, 1};
  taut::DiscretePlan plan;
  taut::Stats stats;
  const taut::Status st = gen.generate({g, q}, plan, taut::Deadline::never(), stats);
  EXPECT_EQ(st.code, taut::Code::InputError);
  EXPECT_NE(st.message.find("one_way_corridors"), std::string::npos) << st.message;
}

// Every move of every agent in `plan` is legal under the lanes.
void expect_with_the_lanes(const taut::Grid& g, const Lanes& lanes, const taut::DiscretePlan& plan) {
  long moved = 0;
  for (int k = 1; k <= plan.steps(); ++k)
    for (std::size_t i = 0; i < plan.configs[k].size(); ++i) {
      const CellId a = plan.configs[k - 1][i], b = plan.configs[k][i];
      if (a == b) continue;
      ++moved;
      ASSERT_FALSE(against_band(g, lanes, g.x_of(a), g.y_of(a), g.x_of(b) - g.x_of(a),
                                g.y_of(b) - g.y_of(a)))
          << "agent " << i << " step " << k << " from (" << g.x_of(a) << ", " << g.y_of(a)
          << ")";
    }
  EXPECT_GT(moved, 0);
}

// Windowed plain PIBT for 20 windows and one-shot LaCAM, with bands of
// `band` rows and columns (0: corridor by corridor).
void expect_plans_keep_to_the_lanes(int band, int connectivity, bool straight) {
  const taut::Grid& g = warehouse();
  const Lanes lanes = band > 0 ? Lanes{band, band} : alternating(g);
  taut::pibt8::Pibt8Options opt;
  opt.connectivity = connectivity;
  opt.straight = straight;
  opt.search = taut::pibt8::Search::None;
  taut::pibt8::Pibt8Generator windowed(opt);
  taut::Query q = taut::random_query(g, 400, 0.35, 5, 8);
  q.lanes = Lanes::of(true, band, band);  // the problem's lanes, as a pipeline gives them
  for (int w = 0; w < 20; ++w) {
    q.horizon = 5;
    taut::DiscretePlan plan;
    taut::Stats stats;
    ASSERT_TRUE(windowed.generate({g, q}, plan, taut::Deadline::never(), stats).ok());
    expect_valid_plan(g, q, plan, connectivity, false);
    expect_with_the_lanes(g, lanes, plan);
    q.starts = plan.configs.back();
  }
  opt.search = taut::pibt8::Search::Lacam;
  taut::pibt8::Pibt8Generator oneshot(opt);
  taut::Query q1 = taut::random_query(g, 200, 0.35, 9, 8);
  q1.lanes = q.lanes;
  taut::DiscretePlan plan;
  taut::Stats stats;
  ASSERT_TRUE(oneshot.generate({g, q1}, plan, taut::Deadline::never(), stats).ok());
  expect_valid_plan(g, q1, plan, connectivity, true);
  expect_with_the_lanes(g, lanes, plan);
}

TEST(Pibt8OneWayCorridors, WindowedAndOneShotPlansNeverMoveAgainstALane) {
  // Bands of one row and column; 0 and 0: corridor by corridor.
  for (const int band : {1, 0})
    for (int connectivity : {8, 4}) {
      SCOPED_TRACE("band " + std::to_string(band) + ", connectivity " + std::to_string(connectivity));
      expect_plans_keep_to_the_lanes(band, connectivity, false);
    }
}

// candidate_order = "straight" ranks by the same directed distances.
TEST(Pibt8OneWayCorridors, StraightCandidatesKeepToTheLanesToo) {
  for (int connectivity : {8, 4}) {
    SCOPED_TRACE("connectivity " + std::to_string(connectivity));
    expect_plans_keep_to_the_lanes(0, connectivity, true);
  }
}

}  // namespace
