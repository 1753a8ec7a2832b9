// Traffic-aware guidance (guidance.hpp): guide paths avoid contraflow when a
// free parallel way exists, their traffic is released as agents walk them,
// PIBT ranks candidates by them, and windowed plans with guidance stay
// disk-safe and deterministic.
#include "guidance.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <deque>

#include "pibt8.hpp"
#include "pibt8_test_util.hpp"
#include "taut/io/instance.hpp"

namespace {

using namespace pibt8_test;
using taut::CellId;
using taut::pibt8::DistanceTable;
using taut::pibt8::GridMoves;
using taut::pibt8::Guidance;
using taut::pibt8::GuidanceOptions;

// Two 14-long corridors (y = 0 and y = 2) joined at both ends.
const std::vector<std::string> kTwoCorridors = {
    "..............",
    ".@@@@@@@@@@@@.",
    "..............",
};

bool uses_row(const taut::Grid& g, const std::vector<CellId>& path, int y) {
  return std::any_of(path.begin(), path.end(), [&](CellId c) { return g.y_of(c) == y; });
}

struct Fleet {
  taut::Grid grid;
  GridMoves moves;
  std::deque<DistanceTable> tables;
  std::vector<const DistanceTable*> table_of;
  std::vector<CellId> starts, goals;

  Fleet(const std::vector<std::string>& rows, int connectivity,
        const std::vector<std::pair<taut::Cell, taut::Cell>>& sg)
      : grid(grid_from_rows(rows)), moves(grid, connectivity) {
    for (const auto& [s, t] : sg) {
      starts.push_back(grid.id(s));
      goals.push_back(grid.id(t));
      tables.emplace_back(moves, goals.back());
      table_of.push_back(&tables.back());
    }
  }
};

TEST(Pibt8Guidance, AGuidePathAvoidsContraflowWhenAParallelCorridorIsFree) {
  for (int connectivity : {8, 4}) {
    // Agent 0 walks the top corridor west; agent 1 wants to go east along it.
    Fleet f(kTwoCorridors, connectivity, {{{13, 0}, {0, 0}}, {{1, 0}, {12, 0}}});
    for (double contraflow : {0.0, 1.0}) {
      Guidance guide;
      guide.attach(f.moves, 2, GuidanceOptions{contraflow, 0.0, 0});
      if (contraflow > 0.0) {  // a traffic cost capped at 0 is no traffic cost
        GuidanceOptions capped{contraflow, 0.0, 0};
        capped.cap = 0.0;
        Guidance blind;
        blind.attach(f.moves, 2, capped);
        blind.advance(f.starts.data());
        blind.update(f.starts.data(), f.goals, f.table_of);
        EXPECT_FALSE(uses_row(f.grid, blind.path(1), 2));
      }
      guide.advance(f.starts.data());
      const auto stats = guide.update(f.starts.data(), f.goals, f.table_of);
      EXPECT_EQ(stats.paths, 2);
      EXPECT_EQ(stats.fallbacks, 0);
      EXPECT_FALSE(uses_row(f.grid, guide.path(0), 2));  // the first one takes the short way
      EXPECT_EQ(guide.path(1).front(), f.starts[1]);
      EXPECT_EQ(guide.path(1).back(), f.goals[1]);
      // Without a contraflow cost agent 1 meets agent 0 head on; with it, it
      // goes round by the free corridor.
      EXPECT_EQ(uses_row(f.grid, guide.path(1), 2), contraflow > 0.0)
          << connectivity << "-connected, contraflow " << contraflow;
      for (std::size_t k = 1; k < guide.path(1).size(); ++k)
        EXPECT_TRUE(taut::adjacent_or_same(f.grid, guide.path(1)[k - 1], guide.path(1)[k],
                                           connectivity));
    }
  }
}

TEST(Pibt8Guidance, TrafficIsCountedAndReleasedAsAgentsWalkTheirPaths) {
  Fleet f(kTwoCorridors, 8, {{{13, 0}, {0, 0}}, {{13, 2}, {0, 2}}});
  Guidance guide;
  guide.attach(f.moves, 2, GuidanceOptions{1.0, 0.0, 0});
  guide.advance(f.starts.data());
  guide.update(f.starts.data(), f.goals, f.table_of);
  const CellId west_of_start = f.grid.id({12, 0});
  const int west = taut::pibt8::move_index(-1, 0);
  EXPECT_EQ(guide.flow(f.starts[0], west), 1);
  EXPECT_EQ(guide.flow(west_of_start, west), 1);
  // Agent 0 steps two cells along its path: those moves carry no traffic now.
  std::vector<CellId> at = f.starts;
  at[0] = f.grid.id({11, 0});
  guide.advance(at.data());
  EXPECT_EQ(guide.cursor(0), 2u);
  EXPECT_EQ(guide.flow(f.starts[0], west), 0);
  EXPECT_EQ(guide.flow(west_of_start, west), 0);
  EXPECT_EQ(guide.flow(at[0], west), 1);
  // On its path the heuristic is its remaining length; one cell off it, one
  // step more; further away, the plain distance table.
  EXPECT_EQ(guide.h(0, at[0], *f.table_of[0]), 11u * 29u);
  EXPECT_LT(guide.h(0, f.grid.id({10, 0}), *f.table_of[0]), guide.h(0, at[0], *f.table_of[0]));
  // Agent 0 is pushed far off its path: it gets a new one at the next update.
  at[0] = f.grid.id({6, 2});
  at[1] = f.grid.id({7, 2});
  guide.advance(at.data());
  EXPECT_EQ(guide.h(0, f.grid.id({5, 2}), *f.table_of[0]), f.table_of[0]->at(f.grid.id({5, 2})));
  const auto stats = guide.update(at.data(), f.goals, f.table_of);
  EXPECT_EQ(stats.paths, 1);  // agent 1 is still on its path
  EXPECT_EQ(guide.path(0).front(), at[0]);
  // Both reach their goals: no traffic is left anywhere.
  guide.advance(f.goals.data());
  for (CellId c = 0; c < CellId(f.grid.size()); ++c)
    for (int m = 1; m <= 8; ++m) EXPECT_EQ(guide.flow(c, m), 0);
}

const taut::Grid& warehouse() {  // 321 x 123, one-wide aisles
  static const taut::Grid g = taut::read_movingai_map(map_path("warehouse-20-40-10-2-1.map"));
  return g;
}

// Windows of 5 steps with new goals every window, as the runner asks them.
std::vector<taut::DiscretePlan> run_windows(taut::pibt8::Pibt8Options opt, int connectivity) {
  opt.search = taut::pibt8::Search::None;
  opt.connectivity = connectivity;
  taut::pibt8::Pibt8Generator gen(opt);
  taut::Query q = taut::random_query(warehouse(), 300, 0.35, 5, 8);
  std::vector<taut::DiscretePlan> plans;
  for (int w = 0; w < 12; ++w) {
    q.horizon = 5;
    taut::DiscretePlan plan;
    taut::Stats stats;
    EXPECT_TRUE(gen.generate({warehouse(), q}, plan, taut::Deadline::never(), stats).ok());
    if (opt.guidance) EXPECT_GT(stats["guide_paths"], 0.0);
    expect_valid_plan(warehouse(), q, plan, connectivity, false);
    q.starts = plan.configs.back();
    const taut::Query next = taut::random_query(warehouse(), 300, 0.35, 100 + w, 8);
    for (std::size_t i = 0; i < q.size(); i += 7) q.goals[i] = next.goals[i];  // new errands
    plans.push_back(std::move(plan));
  }
  return plans;
}

TEST(Pibt8Guidance, WindowedPlansStayValidAndTheSameForASeed) {
  for (int connectivity : {8, 4}) {
    taut::pibt8::Pibt8Options opt;
    opt.guidance = true;
    opt.guide.refresh = 20;
    const auto a = run_windows(opt, connectivity), b = run_windows(opt, connectivity);
    ASSERT_EQ(a.size(), b.size());
    for (std::size_t k = 0; k < a.size(); ++k) EXPECT_EQ(a[k].configs, b[k].configs);
    opt.guidance = false;
    const auto plain = run_windows(opt, connectivity);
    bool differs = false;  // the guide paths change the candidate order
    for (std::size_t k = 0; k < a.size(); ++k) differs |= a[k].configs != plain[k].configs;
    EXPECT_TRUE(differs);
  }
}

}  // namespace

namespace {

// Three 12-long corridors, y = 0, 3 and 6, joined by the first and last
// columns: bands of three rows make them eastbound, westbound, eastbound.
const std::vector<std::string> kThreeCorridors = {
    "............",
    ".@@@@@@@@@@.",
    ".@@@@@@@@@@.",
    "............",
    ".@@@@@@@@@@.",
    ".@@@@@@@@@@.",
    "............",
};

bool moves_west(const taut::Grid& g, const std::vector<CellId>& path, int y) {
  for (std::size_t j = 0; j + 1 < path.size(); ++j)
    if (g.y_of(path[j]) == y && g.y_of(path[j + 1]) == y && g.x_of(path[j + 1]) < g.x_of(path[j]))
      return true;
  return false;
}

}  // namespace

TEST(Pibt8Guidance, OneWayLanesSendAGuidePathRoundByALaneInItsDirection) {
  for (int connectivity : {8, 4}) {
    // Agent 0 goes east along the middle (westbound) corridor, agent 1 west
    // along the top (eastbound) one, agent 2 west along the middle one.
    Fleet f(kThreeCorridors, connectivity,
            {{{1, 3}, {10, 3}}, {{10, 0}, {1, 0}}, {{10, 3}, {1, 3}}});
    for (double one_way : {0.0, 3.0}) {
      GuidanceOptions o{0.0, 0.0, 0};
      o.one_way = one_way;
      o.lane_rows = 3;
      o.lane_columns = 100;  // every column southbound: its own test below
      Guidance guide;
      guide.attach(f.moves, 3, o);
      guide.advance(f.starts.data());
      const auto stats = guide.update(f.starts.data(), f.goals, f.table_of);
      EXPECT_EQ(stats.fallbacks, 0);
      for (int i = 0; i < 3; ++i) {
        EXPECT_EQ(guide.path(i).front(), f.starts[i]);
        EXPECT_EQ(guide.path(i).back(), f.goals[i]);
      }
      // Against its lane the middle corridor is left for an eastbound one.
      EXPECT_EQ(uses_row(f.grid, guide.path(0), 0) || uses_row(f.grid, guide.path(0), 6),
                one_way > 0.0)
          << "connectivity " << connectivity;
      EXPECT_EQ(!moves_west(f.grid, guide.path(1), 0), one_way > 0.0) << "connectivity " << connectivity;
      // With its lane: the straight way, lanes or not.
      EXPECT_FALSE(uses_row(f.grid, guide.path(2), 0));
      EXPECT_FALSE(uses_row(f.grid, guide.path(2), 6));
    }
  }
}

TEST(Pibt8Guidance, OneWayColumnsAlternateByBand) {
  // Two vertical corridors, x = 0 and x = 3, joined at the top and bottom:
  // bands of two columns make x = 0 southbound and x = 3 northbound.
  std::vector<std::string> rows(13, ".@@.");
  rows.front() = rows.back() = "....";
  for (int connectivity : {8, 4}) {
    // Agent 0 goes north along x = 0 (against), agent 1 north along x = 3.
    Fleet f(rows, connectivity, {{{0, 11}, {0, 1}}, {{3, 11}, {3, 1}}});
    GuidanceOptions o{0.0, 0.0, 0};
    o.one_way = 4.0;
    o.lane_rows = 100;
    o.lane_columns = 2;
    Guidance guide;
    guide.attach(f.moves, 2, o);
    guide.advance(f.starts.data());
    guide.update(f.starts.data(), f.goals, f.table_of);
    const auto on_column = [&](const std::vector<CellId>& p, int x) {
      return std::any_of(p.begin(), p.end(), [&](CellId c) {
        return f.grid.x_of(c) == x && f.grid.y_of(c) > 0 && f.grid.y_of(c) < 12;
      });
    };
    EXPECT_TRUE(on_column(guide.path(0), 3)) << "connectivity " << connectivity;
    EXPECT_FALSE(on_column(guide.path(1), 0)) << "connectivity " << connectivity;
  }
}

namespace {

// Agent 0's guide path east along the top corridor of kTwoCorridors, where
// agents stand at x = 4, 4 + step, ... 9, with crowd costs from a radius 1.
std::vector<CellId> path_past_standing_agents(int connectivity, int step, double crowd, double threshold) {
  std::vector<std::pair<taut::Cell, taut::Cell>> sg = {{{1, 0}, {12, 0}}};
  for (int x = 4; x <= 9; x += step) sg.push_back({{x, 0}, {x, 0}});
  Fleet f(kTwoCorridors, connectivity, sg);
  GuidanceOptions o{0.0, 0.0, 0};
  o.crowd = crowd;
  o.crowd_radius = 1;
  o.crowd_threshold = threshold;
  Guidance guide;
  guide.attach(f.moves, sg.size(), o);
  guide.advance(f.starts.data());
  taut::CrowdMap crowds;
  crowds.measure(f.grid, f.starts, 1);
  const auto stats = guide.update(f.starts.data(), f.goals, f.table_of, &crowds);
  EXPECT_EQ(stats.fallbacks, 0);
  EXPECT_EQ(guide.path(0).back(), f.goals[0]);
  return guide.path(0);
}

}  // namespace

TEST(Pibt8Guidance, CrowdCostsSendAGuidePathRoundAJam) {
  const taut::Grid g = grid_from_rows(kTwoCorridors);
  for (int connectivity : {8, 4}) {
    // Six agents stand in the corridor: with crowd costs the path goes round.
    EXPECT_FALSE(uses_row(g, path_past_standing_agents(connectivity, 1, 0.0, 0.5), 2)) << connectivity;
    EXPECT_TRUE(uses_row(g, path_past_standing_agents(connectivity, 1, 5.0, 0.5), 2)) << connectivity;
    // A crowd under the threshold costs nothing: at most two of three cells taken.
    EXPECT_FALSE(uses_row(g, path_past_standing_agents(connectivity, 2, 5.0, 0.7), 2)) << connectivity;
  }
}
