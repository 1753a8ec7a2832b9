// The mapf-visualizer text plan: its exact format, reading it back, and
// `taut plan --format mapf-vis` writing the raw grid plan (not the smoothed one).
#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>
#include <filesystem>
#include <regex>

#include "common/io_helpers.hpp"
#include "render/mapf_vis_file.hpp"
#include "render/render_test_support.hpp"
#include "taut/io/movingai.hpp"

namespace taut::test_support {
namespace {

TEST(MapfVis, OneLinePerStepEveryCellFollowedByAComma) {
  const Grid grid(5, 3);  // not square: x is the column (0..4), y the row (0..2)
  DiscretePlan plan;
  plan.configs = {{grid.id(4, 0), grid.id(0, 2)}, {grid.id(3, 1), grid.id(1, 2)}, {grid.id(3, 2), grid.id(1, 2)}};
  EXPECT_EQ(render::mapf_vis_text(grid, plan), "0:(4,0),(0,2),\n1:(3,1),(1,2),\n2:(3,2),(1,2),\n");
}

TEST(MapfVis, ReadsBackWhatItWrites) {
  TempDir dir("taut_mapf_vis");
  const Grid grid(7, 4);
  DiscretePlan plan;
  plan.configs = {{grid.id(6, 0), grid.id(0, 3), grid.id(2, 1)}, {grid.id(5, 1), grid.id(1, 3), grid.id(2, 2)}};
  render::write_mapf_vis_file(grid, plan, dir.file("p.txt"));
  const auto paths = render::read_mapf_vis_file(dir.file("p.txt"));
  ASSERT_EQ(paths.size(), 3u);
  for (std::size_t i = 0; i < 3; ++i)
    for (std::size_t k = 0; k < 2; ++k) EXPECT_EQ(paths[i][k], grid.cell(plan.configs[k][i])) << i << "," << k;
}

TEST(MapfVis, MalformedLinesNameFileAndLine) {
  TempDir dir("taut_mapf_vis");
  const std::string bad = dir.write("bad.txt", "agents=2\n0:(1,2),(3,4),\n1:(1,2),(3,\n");
  EXPECT_TRUE(contains(input_error([&] { render::read_mapf_vis_file(bad); }), "bad.txt:3:"));
  const std::string uneven = dir.write("uneven.txt", "0:(1,2),(3,4),\n1:(1,2),\n");
  EXPECT_TRUE(contains(input_error([&] { render::read_mapf_vis_file(uneven); }), "uneven.txt:2: 1 agents"));
}

// Distinct consecutive cells.
std::vector<Cell> squeeze(const std::vector<Cell>& cells) {
  std::vector<Cell> out;
  for (const Cell& c : cells)
    if (out.empty() || !(out.back() == c)) out.push_back(c);
  return out;
}

TEST(MapfVis, PlanWritesTheRawGridPlan) {
  TempDir dir("taut_mapf_vis");
  const std::string map = "maps/warehouse-20-40-10-2-1.map", scen = "maps/warehouse-20-40-10-2-1-random-3.scen";
  const std::string query = "plan --map " + map + " --scen " + scen + " --agents 60 --seed 3 -q ";
  // The default pipeline smooths, but --format mapf-vis writes its raw PiBT-8 plan, which is what
  // the raw pipeline alone produces for the same query and seed.
  CliResult r = taut_cli(query + "--format mapf-vis --out " + dir.file("plan.txt"));
  ASSERT_EQ(r.code, 0) << r.output;
  r = taut_cli(query + "--config configs/raw.toml --out " + dir.file("raw.json"));
  ASSERT_EQ(r.code, 0) << r.output;
  const std::string text = slurp(dir.file("plan.txt"));
  std::istringstream lines(text);
  std::string line;
  int k = 0;
  const std::regex shape(R"((\d+):(\(\d+,\d+\),){60})");
  while (std::getline(lines, line)) {
    std::smatch m;
    ASSERT_TRUE(std::regex_match(line, m, shape)) << "line " << k << ": " << line.substr(0, 80);
    EXPECT_EQ(std::stoi(m[1]), k++);
  }
  const auto paths = render::read_mapf_vis_file(dir.file("plan.txt"));
  const auto raw = nlohmann::json::parse(slurp(dir.file("raw.json")));
  const Grid grid = read_movingai_map(map);
  ASSERT_EQ(paths.size(), 60u);
  for (std::size_t i = 0; i < 60; ++i) {
    const auto& a = raw["agents"][i];
    EXPECT_EQ(paths[i].front(), (Cell{a["start"][0], a["start"][1]})) << i;
    EXPECT_EQ(paths[i].back(), (Cell{a["goal"][0], a["goal"][1]})) << i;
    std::vector<Cell> json_cells;
    for (const auto& w : a["path"])
      json_cells.push_back({static_cast<int>(std::lround(w[1].get<double>())),
                            static_cast<int>(std::lround(w[2].get<double>()))});
    EXPECT_EQ(squeeze(paths[i]), squeeze(json_cells)) << "agent " << i;
    for (std::size_t s = 1; s < paths[i].size(); ++s) {  // grid moves: 8-connected steps on free cells
      EXPECT_LE(std::abs(paths[i][s].x - paths[i][s - 1].x), 1);
      EXPECT_LE(std::abs(paths[i][s].y - paths[i][s - 1].y), 1);
      EXPECT_TRUE(grid.free(paths[i][s].x, paths[i][s].y));
    }
  }
}

TEST(MapfVis, DashOutWritesThePlanToStandardOutput) {
  TempDir dir("taut_mapf_vis");
  // A 9 x 4 map (not square) with a wall in the middle.
  const std::string map = dir.write("m.map", "type octile\nheight 4\nwidth 9\nmap\n.........\n....@....\n"
                                             "....@....\n.........\n");
  const std::string query = "plan --map " + map + " --random 3 --seed 5 --format mapf-vis";
  // Standard error is dropped: what is left is standard output alone.
  const CliResult out = run("( cd " + dir.path().string() + " && " + TAUT_CLI + " " + query + " --out - 2>/dev/null )");
  ASSERT_EQ(out.code, 0) << out.output;
  ASSERT_EQ(taut_cli(query + " -q --out " + dir.file("plan.txt")).code, 0);
  EXPECT_EQ(out.output, slurp(dir.file("plan.txt")));  // the plan, and nothing else (no summary)
  EXPECT_TRUE(std::regex_search(out.output, std::regex(R"(^0:(\(\d,\d\),){3}\n)"))) << out.output;
  EXPECT_FALSE(std::filesystem::exists(dir.file("-")));
  // The summary still comes, on standard error.
  const CliResult err = run("( " + std::string(TAUT_CLI) + " " + query + " --out - >/dev/null )");
  EXPECT_TRUE(contains(err.output, "solved: 3 agents")) << err.output;
  // A JSON plan cannot go to standard output.
  EXPECT_EQ(taut_cli("plan --map " + map + " --random 3 --out -").code, 33);
}

}  // namespace
}  // namespace taut::test_support
