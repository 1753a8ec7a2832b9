// Query builders: from MovingAI scenarios and at random; connected components.
#include "taut/io/instance.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <set>
#include <string>

#include "common/io_helpers.hpp"
#include "taut/core/status.hpp"

using namespace taut;
using namespace taut::test_support;

namespace {

const std::string kFixtures = "tests/fixtures/io/";



// five_by_three.map:
//   .@..T
//   ..G@.
//   @...W
// (4, 1) touches the rest only through corners, so it is its own component.
Grid five_by_three() { return read_movingai_map(kFixtures + "five_by_three.map"); }

Scenario scenario(const std::string& rows) {
  return parse_scenario("version 1\n" + rows, "dir/test.scen");
}

std::string row(int sx, int sy, int gx, int gy, int w = 5, int h = 3) {
  return "0\tfive_by_three.map\t" + std::to_string(w) + "\t" + std::to_string(h) + "\t" +
         std::to_string(sx) + "\t" + std::to_string(sy) + "\t" + std::to_string(gx) + "\t" +
         std::to_string(gy) + "\t1\n";
}

// Checks a random or scenario query for validity on `grid`.
void expect_valid(const Grid& grid, const Query& q, std::size_t n, double radius) {
  ASSERT_EQ(q.size(), n);
  ASSERT_EQ(q.starts.size(), n);
  ASSERT_EQ(q.goals.size(), n);
  const auto label = connected_components(grid, 8);
  std::set<CellId> starts, goals;
  for (std::size_t i = 0; i < n; ++i) {
    EXPECT_EQ(q.agents[i].id, static_cast<int>(i));
    EXPECT_EQ(q.agents[i].radius, radius);
    EXPECT_TRUE(grid.free(q.starts[i])) << i;
    EXPECT_TRUE(grid.free(q.goals[i])) << i;
    EXPECT_EQ(label[q.starts[i]], label[q.goals[i]]) << i;
    starts.insert(q.starts[i]);
    goals.insert(q.goals[i]);
  }
  EXPECT_EQ(starts.size(), n);
  EXPECT_EQ(goals.size(), n);
}

// Cells of the largest component, found without connected_components.
std::set<CellId> largest_component_by_flood(const Grid& g) {
  std::vector<char> seen(g.size(), 0);
  std::set<CellId> best;
  for (CellId s = 0; s < static_cast<CellId>(g.size()); ++s) {
    if (!g.free(s) || seen[s]) continue;
    std::set<CellId> comp;
    std::vector<CellId> todo{s};
    seen[s] = 1;
    while (!todo.empty()) {
      const CellId c = todo.back();
      todo.pop_back();
      comp.insert(c);
      const int x = g.x_of(c), y = g.y_of(c);
      const int d[4][2] = {{1, 0}, {-1, 0}, {0, 1}, {0, -1}};
      for (const auto& m : d) {
        const int nx = x + m[0], ny = y + m[1];
        if (g.free(nx, ny) && !seen[g.id(nx, ny)]) {
          seen[g.id(nx, ny)] = 1;
          todo.push_back(g.id(nx, ny));
        }
      }
    }
    if (comp.size() > best.size()) best = std::move(comp);
  }
  return best;
}

}  // namespace

TEST(ConnectedComponents, NoCornerCutting) {
  const Grid g = five_by_three();
  for (int connectivity : {4, 8}) {
    const auto label = connected_components(g, connectivity);
    ASSERT_EQ(label.size(), 15u);
    for (int y = 0; y < 3; ++y)
      for (int x = 0; x < 5; ++x) EXPECT_EQ(label[g.id(x, y)] == -1, g.blocked(x, y));
    // The main region, around the obstacles.
    for (Cell c : {Cell{0, 0}, Cell{0, 1}, Cell{2, 0}, Cell{3, 0}, Cell{1, 2}, Cell{3, 2}})
      EXPECT_EQ(label[g.id(c)], label[g.id(2, 1)]) << c.x << "," << c.y;
    // Reaching (4, 1) from (3, 0) or (3, 2) would cut a corner.
    EXPECT_NE(label[g.id(4, 1)], label[g.id(3, 0)]);
    EXPECT_NE(label[g.id(4, 1)], -1);
  }
}

TEST(ConnectedComponents, DiagonalsAddNothingWithoutCornerCutting) {
  // A legal diagonal move needs both orthogonal cells free, so 8- and
  // 4-connected components are the same partition.
  const Grid g = read_movingai_map("maps/Berlin_1_256.map");
  const auto a = connected_components(g, 8);
  const auto b = connected_components(g, 4);
  std::map<int, int> a_to_b;
  for (std::size_t c = 0; c < a.size(); ++c) {
    ASSERT_EQ(a[c] == -1, b[c] == -1);
    if (a[c] == -1) continue;
    const auto [it, fresh] = a_to_b.emplace(a[c], b[c]);
    EXPECT_EQ(it->second, b[c]) << c;
  }
  std::set<int> images;
  for (auto [from, to] : a_to_b) images.insert(to);
  EXPECT_EQ(images.size(), a_to_b.size());
  EXPECT_GT(a_to_b.size(), 1u);  // Berlin_1_256 has isolated pockets
}

TEST(ConnectedComponents, LargestComponentIsTheFloodsLargest) {
  // A 9 x 4 map cut by a wall at column 3 into 3 x 4 and 5 x 4 rooms.
  Grid g(9, 4);
  for (int y = 0; y < 4; ++y) g.set_blocked(3, y, true);
  const std::vector<CellId> cells = largest_component(g);
  const std::set<CellId> want = largest_component_by_flood(g);
  EXPECT_EQ(std::set<CellId>(cells.begin(), cells.end()), want);
  EXPECT_TRUE(std::is_sorted(cells.begin(), cells.end()));
  EXPECT_EQ(cells.size(), 20u);
  EXPECT_EQ(cells.front(), g.id(4, 0));
  // Two as large: the one holding the lower cell.
  Grid twins(7, 2);
  for (int y = 0; y < 2; ++y) twins.set_blocked(3, y, true);
  EXPECT_EQ(largest_component(twins).front(), twins.id(0, 0));
  Grid walls(4, 3);
  for (int y = 0; y < 3; ++y)
    for (int x = 0; x < 4; ++x) walls.set_blocked(x, y, true);
  EXPECT_TRUE(largest_component(walls).empty());
}

TEST(ConnectedComponents, RejectsOtherConnectivity) {
  const Grid g(3, 2);
  EXPECT_NE(input_error([&] { connected_components(g, 6); }).find("4 or 8"), std::string::npos);
}

TEST(QueryFromScenario, SmallScenario) {
  const Grid g = five_by_three();
  const Scenario s = read_scenario(kFixtures + "five_by_three.scen");
  const Query q = query_from_scenario(g, s, 3, 0.3);
  expect_valid(g, q, 3, 0.3);
  EXPECT_EQ(q.starts[1], g.id(2, 1));
  EXPECT_EQ(q.goals[1], g.id(3, 0));
  EXPECT_EQ(query_from_scenario(g, s, 2, 0.3).size(), 2u);
}

TEST(QueryFromScenario, Berlin) {
  const Grid g = read_movingai_map("maps/Berlin_1_256.map");
  const Scenario s = read_scenario("maps/Berlin_1_256-random-20.scen");
  const Query q = query_from_scenario(g, s, 1000, kDefaultRadius);
  expect_valid(g, q, 1000, kDefaultRadius);
  for (std::size_t i = 0; i < 1000; ++i) {
    ASSERT_EQ(q.starts[i], g.id(s.entries[i].start));
    ASSERT_EQ(q.goals[i], g.id(s.entries[i].goal));
  }
  const std::string msg = input_error([&] { query_from_scenario(g, s, 1001, 0.35); });
  EXPECT_TRUE(contains(msg, "maps/Berlin_1_256-random-20.scen")) << msg;
  EXPECT_TRUE(contains(msg, "holds 1000")) << msg;
}

TEST(QueryFromScenario, Warehouse) {
  const Grid g = read_movingai_map("maps/warehouse-20-40-10-2-1.map");
  const Scenario s = read_scenario("maps/warehouse-20-40-10-2-1-random-3.scen");
  const Query q = query_from_scenario(g, s, static_cast<int>(s.entries.size()), 0.45);
  expect_valid(g, q, s.entries.size(), 0.45);
  EXPECT_EQ(g.x_of(q.starts[0]), s.entries[0].start.x);
  EXPECT_EQ(g.y_of(q.starts[0]), s.entries[0].start.y);
}

TEST(QueryFromScenario, SizeMismatch) {
  const Grid g = read_movingai_map("maps/warehouse-20-40-10-2-1.map");
  const Scenario s = read_scenario("maps/Berlin_1_256-random-20.scen");
  const std::string msg = input_error([&] { query_from_scenario(g, s, 10, 0.35); });
  EXPECT_EQ(msg.rfind("maps/Berlin_1_256-random-20.scen:2:", 0), 0u) << msg;
  EXPECT_TRUE(contains(msg, "scenario says 256x256, map is 321x123")) << msg;
}

TEST(QueryFromScenario, EntryErrorsNameFileAndLine) {
  const Grid g = five_by_three();
  struct Case {
    std::string rows;
    std::string where;
    std::vector<std::string> what;
  };
  const std::string ok = row(0, 0, 3, 2);
  const Case cases[] = {
      {ok + row(5, 1, 0, 1), "dir/test.scen:3:", {"start (5, 1)", "outside"}},
      {ok + row(0, 1, 2, -1), "dir/test.scen:3:", {"goal (2, -1)", "outside"}},
      {ok + row(0, 1, 2, 1) + row(1, 0, 2, 2), "dir/test.scen:4:", {"start (1, 0)", "obstacle"}},
      {ok + row(0, 1, 4, 0), "dir/test.scen:3:", {"goal (4, 0)", "obstacle"}},
      {ok + row(0, 1, 2, 1) + row(0, 0, 2, 2), "dir/test.scen:4:", {"start (0, 0)", "line 2"}},
      {ok + row(0, 1, 2, 1) + row(1, 1, 2, 1), "dir/test.scen:4:", {"goal (2, 1)", "line 3"}},
      {ok + row(3, 0, 4, 1), "dir/test.scen:3:", {"goal (4, 1)", "not reachable", "start (3, 0)"}},
      {ok + row(0, 1, 2, 1, 3, 5), "dir/test.scen:3:", {"scenario says 3x5, map is 5x3"}},
  };
  for (const Case& c : cases) {
    const Scenario s = scenario(c.rows);
    const std::string msg = input_error([&] { query_from_scenario(g, s, static_cast<int>(s.entries.size()), 0.35); });
    EXPECT_EQ(msg.rfind(c.where, 0), 0u) << c.rows << " -> " << msg;
    for (const auto& w : c.what) EXPECT_TRUE(contains(msg, w)) << c.rows << " -> " << msg;
    EXPECT_EQ(msg.find('\n'), std::string::npos) << msg;
  }
}

TEST(QueryFromScenario, AgentCountAndRadius) {
  const Grid g = five_by_three();
  const Scenario s = read_scenario(kFixtures + "five_by_three.scen");
  for (int n : {0, -2}) {
    const std::string msg = input_error([&] { query_from_scenario(g, s, n, 0.35); });
    EXPECT_TRUE(contains(msg, "five_by_three.scen")) << msg;
    EXPECT_TRUE(contains(msg, "positive")) << msg;
  }
  std::string msg = input_error([&] { query_from_scenario(g, s, 4, 0.35); });
  EXPECT_TRUE(contains(msg, "holds 3")) << msg;
  for (double r : {0.0, 0.5, -0.1, 0.7}) {
    msg = input_error([&] { query_from_scenario(g, s, 3, r); });
    EXPECT_TRUE(contains(msg, "five_by_three.scen")) << msg;
    EXPECT_TRUE(contains(msg, "radius")) << msg;
  }
  EXPECT_NO_THROW(query_from_scenario(g, s, 3, 0.49));
  EXPECT_NO_THROW(query_from_scenario(g, s, 3, 0.01));
}

TEST(RandomQuery, WarehouseIsValidAndInTheLargestComponent) {
  const Grid g = read_movingai_map("maps/warehouse-20-40-10-2-1.map");
  const std::set<CellId> largest = largest_component_by_flood(g);
  for (int connectivity : {8, 4}) {
    const Query q = random_query(g, 500, 0.3, 42, connectivity);
    expect_valid(g, q, 500, 0.3);
    EXPECT_EQ(q.seed, 42u);
    for (std::size_t i = 0; i < q.size(); ++i) {
      EXPECT_TRUE(largest.count(q.starts[i])) << i;
      EXPECT_TRUE(largest.count(q.goals[i])) << i;
      EXPECT_NE(q.starts[i], q.goals[i]) << i;
    }
  }
}

TEST(RandomQuery, DeterministicPerSeed) {
  const Grid g = read_movingai_map("maps/warehouse-20-40-10-2-1.map");
  const Query a = random_query(g, 300, 0.35, 7);
  const Query b = random_query(g, 300, 0.35, 7);
  EXPECT_EQ(a.starts, b.starts);
  EXPECT_EQ(a.goals, b.goals);
  const Query c = random_query(g, 300, 0.35, 8);
  EXPECT_NE(a.starts, c.starts);
  EXPECT_NE(a.goals, c.goals);
  // Fewer agents from the same seed are a prefix of the same draw.
  const Query d = random_query(g, 100, 0.35, 7);
  EXPECT_TRUE(std::equal(d.starts.begin(), d.starts.end(), a.starts.begin()));
}

TEST(RandomQuery, FillsAComponentExactly) {
  // Two components: 3 cells on the left, 6 on the right.
  const Grid g = parse_movingai_map("type octile\nheight 3\nwidth 4\nmap\n.@..\n.@..\n.@..\n", "two.map");
  for (std::uint64_t seed = 0; seed < 50; ++seed) {
    const Query q = random_query(g, 6, 0.35, seed);
    expect_valid(g, q, 6, 0.35);
    for (std::size_t i = 0; i < 6; ++i) {
      EXPECT_GE(g.x_of(q.starts[i]), 2);
      EXPECT_GE(g.x_of(q.goals[i]), 2);
      EXPECT_NE(q.starts[i], q.goals[i]);
    }
  }
  const std::string msg = input_error([&] { random_query(g, 7, 0.35, 1); });
  EXPECT_TRUE(contains(msg, "6 cells")) << msg;
}

TEST(RandomQuery, Errors) {
  const Grid one = parse_movingai_map("type octile\nheight 2\nwidth 2\nmap\n.@\n@@\n", "one.map");
  // Errors name the map file first ("which file?").
  const std::string few = input_error([&] { random_query(one, 1, 0.35, 0); });
  EXPECT_EQ(few.rfind("one.map: ", 0), 0u) << few;
  EXPECT_TRUE(contains(few, "too few")) << few;
  const Grid none = parse_movingai_map("type octile\nheight 1\nwidth 2\nmap\n@@\n", "none.map");
  EXPECT_EQ(input_error([&] { random_query(none, 1, 0.35, 0); }), "none.map: no free cell");
  const Grid g(4, 3);
  EXPECT_TRUE(contains(input_error([&] { random_query(g, 0, 0.35, 0); }), "positive"));
  EXPECT_TRUE(contains(input_error([&] { random_query(g, 2, 0.5, 0); }), "radius"));
  EXPECT_TRUE(contains(input_error([&] { random_query(g, 2, 0.35, 0, 3); }), "4 or 8"));
}
