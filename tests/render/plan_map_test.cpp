// taut render and taut validate without --map: they use the map the plan
// records (beside the plan file first, then as recorded), refuse a different
// map of the same name and size by the hash the plan records, read old plans
// without a hash, and take a pipeline's graph stage (--config) instead.
// Every input is made here, in a temporary folder.
#include <gtest/gtest.h>

#include <filesystem>

#include "common/io_helpers.hpp"
#include "render/render_test_support.hpp"
#include "taut/io/compact_plan.hpp"
#include "taut/io/movingai.hpp"
#include "taut/io/plan_file.hpp"

namespace taut::test_support {
namespace {

namespace fs = std::filesystem;

// 9 wide, 5 high (not square); `wall` is the column of the wall in row 1.
std::string map_text(int wall) {
  std::string row1(9, '.');
  row1[static_cast<std::size_t>(wall)] = '@';
  return "type octile\nheight 5\nwidth 9\nmap\n.........\n" + row1 + "\n....@....\n.........\n.........\n";
}

// Two agents along rows 3 and 4, clear of any wall in row 1.
PlanFile plan_on(const std::string& map_name, const Grid& grid) {
  PlanFile p;
  p.map = map_name;
  p.width = 9;
  p.height = 5;
  p.map_hash = map_hash(grid);
  p.agents = {{1, 0.35}, {2, 0.35}};
  p.starts = {{0, 3}, {8, 4}};
  p.goals = {{8, 3}, {0, 4}};
  p.trajectories = {Trajectory{{{0, 0, 3}, {8, 8, 3}}}, Trajectory{{{0, 8, 4}, {8, 0, 4}}}};
  p.solved = true;
  return p;
}

// Runs taut in `cwd`.
CliResult taut_in(const fs::path& cwd, const std::string& args) {
  return run("cd '" + cwd.string() + "' && " + TAUT_CLI + " " + args);
}

int lines(const std::string& s) { return static_cast<int>(std::count(s.begin(), s.end(), '\n')); }

TEST(PlanMap, RenderAndValidateUseTheMapBesideThePlan) {
  TempDir dir("taut_plan_map");
  const std::string map = dir.write("bay.map", map_text(2));
  write_plan_file(plan_on("bay.map", read_movingai_map(map)), dir.file("plan.json"));
  // From another folder: the plan names bay.map, which is beside it.
  CliResult r = taut_cli("render " + dir.file("plan.json") + " --out " + dir.file("plan.svg"));
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_TRUE(fs::exists(dir.file("plan.svg")));
  r = taut_cli("validate " + dir.file("plan.json"));
  EXPECT_EQ(r.code, 0) << r.output;
  EXPECT_TRUE(contains(r.output, "ok: 2 agents")) << r.output;
}

TEST(PlanMap, APlanRecordsTheMapAsGivenAndFindsItFromThere) {
  TempDir dir("taut_plan_map");
  fs::create_directories(dir.path() / "maps");
  fs::create_directories(dir.path() / "out");
  dir.write("maps/bay.map", map_text(2));
  CliResult r = taut_in(dir.path(), "plan --map maps/bay.map --random 3 -q --out out/p.json");
  ASSERT_EQ(r.code, 0) << r.output;
  const PlanFile p = read_plan_file(dir.file("out/p.json"));
  EXPECT_EQ(p.map, "maps/bay.map");
  EXPECT_EQ(p.map_hash, map_hash(read_movingai_map(dir.file("maps/bay.map"))));
  // Not beside the plan (out/maps/bay.map), but where it was given.
  r = taut_in(dir.path(), "render out/p.json --out out/p.png -q");
  EXPECT_EQ(r.code, 0) << r.output;
  r = taut_in(dir.path(), "validate out/p.json");
  EXPECT_EQ(r.code, 0) << r.output;
  // From elsewhere it is in neither place: both are named, exit 30, nothing written.
  r = taut_in(dir.path() / "out", "render p.json --out q.svg");
  EXPECT_EQ(r.code, 30) << r.output;
  EXPECT_TRUE(contains(r.output, "maps/bay.map")) << r.output;
  EXPECT_TRUE(contains(r.output, "--map")) << r.output;
  EXPECT_EQ(lines(r.output), 1) << r.output;
  EXPECT_FALSE(fs::exists(dir.file("out/q.svg")));
  EXPECT_EQ(taut_in(dir.path() / "out", "validate p.json").code, 30);
}

TEST(PlanMap, ADifferentMapOfTheSameNameAndSizeIsRefused) {
  TempDir dir("taut_plan_map");
  const std::string map = dir.write("bay.map", map_text(2));
  write_plan_file(plan_on("bay.map", read_movingai_map(map)), dir.file("plan.json"));
  dir.write("bay.map", map_text(6));  // the wall moved: same name, same size
  for (const std::string& cmd : {"render " + dir.file("plan.json") + " --out " + dir.file("plan.svg"),
                                 "validate " + dir.file("plan.json"),
                                 "validate " + dir.file("plan.json") + " --map " + map}) {
    const CliResult r = taut_cli(cmd);
    EXPECT_EQ(r.code, 30) << cmd << "\n" << r.output;
    EXPECT_TRUE(contains(r.output, "differs from the one the plan was made on (hash fnv1a64:")) << r.output;
    EXPECT_EQ(lines(r.output), 1) << r.output;
  }
  EXPECT_FALSE(fs::exists(dir.file("plan.svg")));
  // A plan written before hashes were recorded is still drawn and checked on it.
  std::string old = slurp(dir.file("plan.json"));
  const std::size_t at = old.find("\n  \"map_hash\"");
  ASSERT_NE(at, std::string::npos);
  old.erase(at, old.find('\n', at + 1) - at);
  dir.write("old.json", old);
  EXPECT_EQ(taut_cli("render " + dir.file("old.json") + " --out " + dir.file("old.svg") + " -q").code, 0);
  EXPECT_EQ(taut_cli("validate " + dir.file("old.json")).code, 0);
}

TEST(PlanMap, ACompactRunFindsItsMapAndRefusesAnother) {
  TempDir dir("taut_plan_map");
  dir.write("bay.map", map_text(2));
  CliResult r = taut_in(dir.path(), "run --map bay.map --agents 3 --tasks random --rate 1 --steps 12 -q --out run.tpc");
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_EQ(CompactPlanReader(dir.file("run.tpc")).header().map_hash,
            map_hash(read_movingai_map(dir.file("bay.map"))));
  r = taut_cli("validate " + dir.file("run.tpc"));
  EXPECT_EQ(r.code, 0) << r.output;
  r = taut_cli("render " + dir.file("run.tpc") + " --out " + dir.file("run.png") + " -q");
  EXPECT_EQ(r.code, 0) << r.output;
  // Cut short, it is named in the message; no temporary file of another name.
  const std::string text = slurp(dir.file("run.tpc"));
  dir.write("cut.tpc", text.substr(0, text.size() - 4));
  for (const std::string& cmd : {"render " + dir.file("cut.tpc") + " --out " + dir.file("cut.svg"),
                                 "validate " + dir.file("cut.tpc")}) {
    r = taut_cli(cmd);
    EXPECT_EQ(r.code, 30) << r.output;
    EXPECT_EQ(r.output.rfind("taut: " + dir.file("cut.tpc") + ": ", 0), 0u) << r.output;
    EXPECT_FALSE(contains(r.output, ".json")) << r.output;
    EXPECT_EQ(lines(r.output), 1) << r.output;
  }
  dir.write("bay.map", map_text(6));
  r = taut_cli("validate " + dir.file("run.tpc"));
  EXPECT_EQ(r.code, 30) << r.output;
  EXPECT_TRUE(contains(r.output, "differs from the one the plan was made on")) << r.output;
  EXPECT_EQ(taut_cli("render " + dir.file("run.tpc") + " --out " + dir.file("x.svg")).code, 30);
}

TEST(PlanMap, RenderTakesAPipelinesGraphStageLikeValidate) {
  TempDir dir("taut_plan_map");
  fs::create_directories(dir.path() / "other");
  dir.write("bay.map", map_text(2));
  dir.write("other/bay.map", map_text(6));
  const std::string graph = "[pipeline]\nstages = [\"graph\", \"generator\"]\n[generator]\ntype = \"pibt8\"\n"
                            "[graph]\ntype = \"movingai\"\nfile = ";
  const std::string config = dir.write("bay.toml", graph + "\"bay.map\"\n");
  const std::string other = dir.write("other.toml", graph + "\"other/bay.map\"\n");
  CliResult r = taut_cli("plan --config " + config + " --random 3 -q --out " + dir.file("p.json"));
  ASSERT_EQ(r.code, 0) << r.output;
  r = taut_cli("render " + dir.file("p.json") + " --config " + config + " --out " + dir.file("p.svg") + " -q");
  EXPECT_EQ(r.code, 0) << r.output;
  EXPECT_TRUE(fs::exists(dir.file("p.svg")));
  EXPECT_EQ(taut_cli("validate " + dir.file("p.json") + " --config " + config).code, 0);
  // The other pipeline builds a map of the same name and size with the wall moved.
  r = taut_cli("render " + dir.file("p.json") + " --config " + other + " --out " + dir.file("q.svg"));
  EXPECT_EQ(r.code, 30) << r.output;
  EXPECT_TRUE(contains(r.output, "differs from the one the plan was made on")) << r.output;
  EXPECT_EQ(taut_cli("validate " + dir.file("p.json") + " --config " + other).code, 30);
}

TEST(PlanMap, APlanOnAnOctoMapSliceAsksForTheConfig) {
  TempDir dir("taut_plan_map");
  const std::string map = dir.write("bay.map", map_text(2));
  write_plan_file(plan_on("building.bt", read_movingai_map(map)), dir.file("plan.json"));
  for (const std::string& cmd : {"render " + dir.file("plan.json") + " --out " + dir.file("p.svg"),
                                 "validate " + dir.file("plan.json")}) {
    const CliResult r = taut_cli(cmd);
    EXPECT_EQ(r.code, 33) << r.output;
    EXPECT_TRUE(contains(r.output, "a slice of building.bt: give --config")) << r.output;
  }
}

TEST(PlanMap, ValidateShowMustNotBeNegative) {
  TempDir dir("taut_plan_map");
  const std::string map = dir.write("bay.map", map_text(2));
  write_plan_file(plan_on("bay.map", read_movingai_map(map)), dir.file("plan.json"));
  const CliResult r = taut_cli("validate " + dir.file("plan.json") + " --show -1");
  EXPECT_EQ(r.code, 33) << r.output;
  EXPECT_TRUE(contains(r.output, "--show")) << r.output;
  EXPECT_EQ(taut_cli("validate " + dir.file("plan.json") + " --show 0").code, 0);
}

}  // namespace
}  // namespace taut::test_support
