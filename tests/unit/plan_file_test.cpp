// The plan file (JSON) and atomic file writes.
#include "taut/io/plan_file.hpp"

#include <gtest/gtest.h>
#include <sys/resource.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <numbers>
#include <regex>
#include <sstream>
#include <string>

#include "common/io_helpers.hpp"
#include "taut/core/status.hpp"

namespace fs = std::filesystem;
using namespace taut;
using namespace taut::test_support;

namespace {

const std::string kFixtures = "tests/fixtures/io/";





PlanFile sample_plan() {
  PlanFile p;
  p.map = "warehouse \"east\".map";
  p.width = 7;
  p.height = 4;
  p.agents = {{0, 0.35}, {3, 0.1 + 0.2}};
  p.starts = {{0, 0}, {6, 3}};
  p.goals = {{6, 0}, {1, 2}};
  Trajectory a, b;
  a.waypoints = {{0.0, 0.0, 0.0}, {1.0 / 3.0, 0.1, 1e-17}, {std::sqrt(2.0), std::numbers::pi, 0.7}, {5.0, 6.0, 0.0}};
  b.waypoints = {{2.0, 6.0, 3.0}};
  p.trajectories = {a, b};
  p.solved = true;
  p.stats = {{"makespan", 5.0}, {"sum_of_costs", 7.0}, {"length", 12.345678901234567}, {"tiny", 4.9e-324}};
  p.timings_ms = {{"generate", 0.123456789}, {"total", 1e300}};
  return p;
}

void expect_same(const PlanFile& a, const PlanFile& b) {
  EXPECT_EQ(a.map, b.map);
  EXPECT_EQ(a.width, b.width);
  EXPECT_EQ(a.height, b.height);
  ASSERT_EQ(a.agents.size(), b.agents.size());
  for (std::size_t i = 0; i < a.agents.size(); ++i) {
    EXPECT_EQ(a.agents[i].id, b.agents[i].id);
    EXPECT_EQ(a.agents[i].radius, b.agents[i].radius);  // bit-exact
    EXPECT_EQ(a.starts[i], b.starts[i]);
    EXPECT_EQ(a.goals[i], b.goals[i]);
    const auto& wa = a.trajectories[i].waypoints;
    const auto& wb = b.trajectories[i].waypoints;
    ASSERT_EQ(wa.size(), wb.size());
    for (std::size_t k = 0; k < wa.size(); ++k) {
      EXPECT_EQ(wa[k].t, wb[k].t);
      EXPECT_EQ(wa[k].x, wb[k].x);
      EXPECT_EQ(wa[k].y, wb[k].y);
    }
  }
  EXPECT_EQ(a.solved, b.solved);
  EXPECT_EQ(a.stats, b.stats);
  EXPECT_EQ(a.timings_ms, b.timings_ms);
}

// A valid plan file text with `from` replaced by `to`.
std::string edited(const std::string& from, const std::string& to) {
  std::string text = slurp(kFixtures + "two_agents.plan.json");
  const auto at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return text.replace(at, from.size(), to);
}

}  // namespace

TEST(PlanFile, JsonLayout) {
  const nlohmann::json j = nlohmann::json::parse(plan_to_json(sample_plan()));
  EXPECT_EQ(j["format"], "taut-plan");
  EXPECT_EQ(j["version"], 2);
  EXPECT_EQ(j["map"], "warehouse \"east\".map");
  EXPECT_EQ(j["width"], 7);
  EXPECT_EQ(j["height"], 4);
  ASSERT_EQ(j["agents"].size(), 2u);
  const auto& a = j["agents"][1];
  EXPECT_EQ(a["id"], 3);
  EXPECT_EQ(a["start"], nlohmann::json::parse("[6, 3]"));
  EXPECT_EQ(a["goal"], nlohmann::json::parse("[1, 2]"));
  EXPECT_EQ(a["path"], nlohmann::json::parse("[[2.0, 6.0, 3.0]]"));
  EXPECT_EQ(j["agents"][0]["path"].size(), 4u);
  EXPECT_EQ(j["agents"][0]["path"][3], nlohmann::json::parse("[5, 6, 0]"));
  EXPECT_EQ(j["stats"]["solved"], true);
  EXPECT_EQ(j["stats"]["makespan"], 5.0);
  EXPECT_TRUE(j["stats"]["timings_ms"]["generate"].is_number());
  EXPECT_EQ(j["stats"]["timings_ms"].size(), 2u);
}

TEST(PlanFile, RoundTripIsExact) {
  TempDir dir("taut_plan_file");
  const PlanFile p = sample_plan();
  const std::string path = dir.file("plan.json");
  write_plan_file(p, path);
  expect_same(p, read_plan_file(path));
  EXPECT_EQ(dir.listing(), std::vector<std::string>{"plan.json"});  // no temporary left
  // Writing again replaces the file.
  PlanFile q = p;
  q.solved = false;
  q.trajectories[1].waypoints.push_back({3.5, 5.0, 3.0});
  write_plan_file(q, path);
  expect_same(q, read_plan_file(path));
  EXPECT_EQ(dir.listing(), std::vector<std::string>{"plan.json"});
}

// A map with a world frame (7 x 4, 0.05 m per cell, origin (-1.5, 2.25)):
// the frame recorded; in metres, x grows from the origin by cells and y from
// the bottom row up; read back in plan coordinates.
TEST(PlanFile, FrameAndPathsInMetres) {
  TempDir dir("taut_plan_frame");
  PlanFile p = sample_plan();
  p.frame = {true, 0.05, -1.5, 2.25, false};
  const std::string cells = dir.file("cells.json"), metres = dir.file("m.json");
  write_plan_file(p, cells);
  p.frame.metres = true;
  write_plan_file(p, metres);
  const auto c = nlohmann::json::parse(slurp(cells)), m = nlohmann::json::parse(slurp(metres));
  EXPECT_EQ(c["version"], 2);
  EXPECT_EQ(m["version"], 3);
  EXPECT_EQ(c["frame"], nlohmann::json::parse(R"({"resolution": 0.05, "origin": [-1.5, 2.25], "units": "cells"})"));
  EXPECT_EQ(m["frame"]["units"], "m");
  // Agent 0's last waypoint (5, 6, 0): column 6 of 7, the top row of 4.
  const auto& last = m["agents"][0]["path"][3];
  EXPECT_DOUBLE_EQ(last[0].get<double>(), 5.0);
  EXPECT_NEAR(last[1].get<double>(), -1.5 + 6.5 * 0.05, 1e-12);
  EXPECT_NEAR(last[2].get<double>(), 2.25 + 3.5 * 0.05, 1e-12);
  EXPECT_EQ(m["agents"][1]["start"], c["agents"][1]["start"]);  // cells stay cells
  const PlanFile back = read_plan_file(metres);
  EXPECT_TRUE(back.frame.recorded && back.frame.metres);
  EXPECT_EQ(back.frame.resolution, 0.05);
  for (std::size_t i = 0; i < p.trajectories.size(); ++i)
    for (std::size_t k = 0; k < p.trajectories[i].waypoints.size(); ++k) {
      const Waypoint& a = p.trajectories[i].waypoints[k];
      const Waypoint& b = back.trajectories[i].waypoints[k];
      EXPECT_EQ(a.t, b.t);
      EXPECT_NEAR(a.x, b.x, 1e-9);
      EXPECT_NEAR(a.y, b.y, 1e-9);
    }
  EXPECT_EQ(back.trajectories[1].waypoints[0].x, 6.0);  // cell centres read back exactly
  EXPECT_EQ(back.trajectories[1].waypoints[0].y, 3.0);
  EXPECT_FALSE(read_plan_file(cells).frame.metres);
}

TEST(PlanFile, EmptyPlanAndNonFiniteStats) {
  TempDir dir("taut_plan_file");
  PlanFile p;
  p.map = "m";
  p.width = 2;
  p.height = 1;
  p.stats["broken"] = std::nan("");
  write_plan_file(p, dir.file("empty.json"));
  const PlanFile r = read_plan_file(dir.file("empty.json"));
  EXPECT_TRUE(r.agents.empty());
  EXPECT_FALSE(r.solved);
  ASSERT_EQ(r.stats.count("broken"), 1u);
  EXPECT_TRUE(std::isnan(r.stats.at("broken")));
}

TEST(PlanFile, InconsistentPlanIsRefused) {
  PlanFile p = sample_plan();
  p.goals.pop_back();
  EXPECT_THROW(plan_to_json(p), Error);
  p = sample_plan();
  p.stats["solved"] = 1.0;
  EXPECT_THROW(plan_to_json(p), Error);
}

TEST(PlanFile, ReadsHandWrittenFile) {
  const PlanFile p = read_plan_file(kFixtures + "two_agents.plan.json");
  EXPECT_EQ(p.map, "five_by_three.map");
  EXPECT_EQ(p.width, 5);
  EXPECT_EQ(p.height, 3);
  ASSERT_EQ(p.agents.size(), 2u);
  EXPECT_EQ(p.agents[1].id, 7);
  EXPECT_EQ(p.agents[1].radius, 0.25);
  EXPECT_EQ(p.starts[0], (Cell{0, 0}));
  EXPECT_EQ(p.goals[0], (Cell{3, 2}));
  ASSERT_EQ(p.trajectories[0].waypoints.size(), 4u);
  EXPECT_EQ(p.trajectories[0].waypoints[2].t, 2.5);
  EXPECT_EQ(p.trajectories[0].waypoints[2].x, 2.0);
  EXPECT_EQ(p.trajectories[0].waypoints[2].y, 1.25);
  EXPECT_TRUE(p.solved);
  EXPECT_EQ(p.stats, (Stats{{"makespan", 4.0}, {"length", 3.75}}));
  EXPECT_EQ(p.timings_ms.at("total"), 12.25);
}

TEST(PlanFile, SyntaxErrorGivesLineAndColumn) {
  TempDir dir("taut_plan_file");
  // Line 3 of the fixture is `  "version": 1,`; drop its colon.
  const std::string path = dir.write("bad.json", edited("\"version\": 1", "\"version\" 1"));
  const std::string msg = input_error([&] { read_plan_file(path); });
  EXPECT_EQ(msg.rfind(path + ":3:13:", 0), 0u) << msg;
  const std::string cut = dir.write("cut.json", slurp(kFixtures + "two_agents.plan.json").substr(0, 60));
  EXPECT_EQ(input_error([&] { read_plan_file(cut); }).rfind(cut + ":", 0), 0u);
}

TEST(PlanFile, StructureErrorsNameFileAndPlace) {
  TempDir dir("taut_plan_file");
  struct Case {
    std::string from, to;
    std::vector<std::string> what;
  };
  const Case cases[] = {
      {"\"agents\"", "\"robots\"", {"missing \"agents\""}},
      {"\"taut-plan\"", "\"other\"", {"format", "\"other\""}},
      {"\"version\": 1", "\"version\": 4", {"version 4"}},
      {"[1, 0, 1]", "[1, 0]", {"agents[0].path[1]", "[t, x, y]"}},
      {"[1, 0, 1]", "[1, \"0\", 1]", {"agents[0].path[1]", "[t, x, y]"}},
      {"[2.5, 2, 1.25]", "[1, 2, 1.25]", {"agents[0].path[2]", "does not increase"}},
      {"[0, 4, 1]]", "[0, 4, 1], [0, 4, 1]]", {"agents[1].path[1]", "does not increase"}},
      {"\"id\": 7", "\"id\": 0", {"agents[1].id", "twice"}},
      {"\"id\": 7", "\"ident\": 7", {"agents[1]", "missing \"id\""}},
      {"\"radius\": 0.25", "\"radius\": 0.5", {"agents[1].radius"}},
      {"\"goal\": [3, 2]", "\"goal\": [5, 2]", {"agents[0].goal", "outside"}},
      {"\"start\": [4, 1]", "\"start\": [4]", {"agents[1].start", "[x, y]"}},
      {"\"solved\": true", "\"solved\": 1", {"stats.solved"}},
      {"\"width\": 5", "\"width\": \"5\"", {"width", "integer"}},
      {"[[0, 4, 1]]", "5", {"agents[1].path", "expected an array"}},
      {"\"agents\": [", "\"agents\": [7, ", {"agents[0]", "expected an object"}},
      {"\"path\": [[0, 0, 0]", "\"path\": [[0, 0, null]", {"agents[0].path[0]", "[t, x, y]"}},
  };
  for (const Case& c : cases) {
    const std::string path = dir.write("bad.json", edited(c.from, c.to));
    const std::string msg = input_error([&] { read_plan_file(path); });
    EXPECT_TRUE(std::regex_search(msg, std::regex("^" + path + ":\\d+:\\d+: "))) << c.to << " -> " << msg;
    for (const auto& w : c.what) EXPECT_TRUE(contains(msg, w)) << c.to << " -> " << msg;
  }
  const std::string msg = input_error([] { read_plan_file("no/such/plan.json"); });
  EXPECT_TRUE(contains(msg, "no/such/plan.json: cannot open")) << msg;
  const std::string array = dir.write("array.json", "[1, 2]");
  EXPECT_TRUE(contains(input_error([&] { read_plan_file(array); }), "object"));
}

// "file:line:col: " of the first `needle` in `text` (1-based, bytes).
std::string position_prefix(const std::string& path, const std::string& text, const std::string& needle) {
  const std::size_t at = text.find(needle);
  EXPECT_NE(at, std::string::npos) << needle;
  const std::size_t line = 1 + std::count(text.begin(), text.begin() + at, '\n');
  const std::size_t line_start = text.rfind('\n', at) == std::string::npos ? 0 : text.rfind('\n', at) + 1;
  return path + ":" + std::to_string(line) + ":" + std::to_string(at - line_start + 1) + ": ";
}

TEST(PlanFile, ContentErrorsCarryTheLineAndColumnOfTheValue) {
  TempDir dir("taut_plan_file");
  struct Case {
    std::string from, to, at;
  };
  const Case cases[] = {
      {"[2.5, 2, 1.25]", "[0.5, 2, 1.25]", "[0.5, 2, 1.25]"},  // agents[0].path[2]: t does not increase
      {"\"radius\": 0.25", "\"radius\": 0.5", "0.5"},         // agents[1].radius
      {"\"solved\": true", "\"solved\": 1", "1,\n    \"makespan\""},
      {"\"width\": 5", "\"width\": \"5\"", "\"5\""},
  };
  for (const Case& c : cases) {
    const std::string text = edited(c.from, c.to);
    const std::string path = dir.write("bad.json", text);
    const std::string msg = input_error([&] { read_plan_file(path); });
    EXPECT_EQ(msg.rfind(position_prefix(path, text, c.at), 0), 0u) << c.to << " -> " << msg;
  }
}

TEST(PlanFile, DeepNestingIsRefusedWithAPositionAndAShortLine) {
  TempDir dir("taut_plan_file");
  const std::size_t depth = 100000;
  const std::string deep = std::string(depth, '[') + std::string(depth, ']');
  for (const auto& [from, to] : {std::pair<std::string, std::string>{"\"taut-plan\"", deep},
                                 {"\"width\": 5", "\"width\": " + deep},
                                 {"[1, 0, 1]", "[1, 0, " + deep + "]"}}) {
    const std::string text = edited(from, to);
    const std::string path = dir.write("deep.json", text);
    const std::string msg = input_error([&] { read_plan_file(path); });
    EXPECT_TRUE(std::regex_search(msg, std::regex("^" + path + ":\\d+:\\d+: nested deeper than 32 levels$")))
        << msg.substr(0, 300);
  }
}

TEST(PlanFile, BadValuesAreQuotedShort) {
  TempDir dir("taut_plan_file");
  const std::string long_string = "\"" + std::string(10000, 'x') + "\"";
  for (const auto& [from, to] : {std::pair<std::string, std::string>{"\"width\": 5", "\"width\": " + long_string},
                                 {"\"taut-plan\"", long_string},
                                 {"\"solved\": true", "\"solved\": " + long_string}}) {
    const std::string path = dir.write("long.json", edited(from, to));
    const std::string msg = input_error([&] { read_plan_file(path); });
    EXPECT_LT(msg.size(), path.size() + 120) << msg.substr(0, 300);
    EXPECT_TRUE(contains(msg, "xxx...")) << msg.substr(0, 300);
  }
}

TEST(PlanFile, NumbersOutsideADoubleAreInputErrorsWithAPosition) {
  TempDir dir("taut_plan_file");
  for (const char* big : {"1e999", "-1e999", "1" "000000000000000000000000000000000000000000000000000000"
                                              "e300"}) {
    const std::string text = edited("[1, 0, 1]", std::string("[1, ") + big + ", 1]");
    const std::string path = dir.write("big.json", text);
    const std::string msg = input_error([&] { read_plan_file(path); });
    EXPECT_EQ(msg.rfind(position_prefix(path, text, big) + "number ", 0), 0u) << msg;
    EXPECT_TRUE(contains(msg, "is out of range")) << msg;
  }
}

TEST(PlanFile, DuplicateKeysAreRefused) {
  TempDir dir("taut_plan_file");
  const std::string text = edited("\"height\": 3", "\"height\": 3, \"width\": 9");
  const std::string path = dir.write("dup.json", text);
  const std::string msg = input_error([&] { read_plan_file(path); });
  EXPECT_EQ(msg, position_prefix(path, text, "\"width\": 9") + "key \"width\" appears twice in one object");
  const std::string inner = edited("\"id\": 7,", "\"id\": 7, \"id\": 8,");
  EXPECT_TRUE(contains(input_error([&] { read_plan_file(dir.write("dup2.json", inner)); }),
                       "key \"id\" appears twice"));
}

TEST(AtomicWrite, MissingFolderCreatesNothing) {
  TempDir dir("taut_plan_file");
  const std::string path = dir.file("no/such/folder/plan.json");
  const std::string msg = input_error([&] { write_plan_file(sample_plan(), path); });
  EXPECT_TRUE(contains(msg, path)) << msg;
  EXPECT_FALSE(fs::exists(path));
  EXPECT_TRUE(dir.listing().empty());
}

TEST(AtomicWrite, FailedRenameLeavesTargetAndNoTemporary) {
  TempDir dir("taut_plan_file");
  // The target is a non-empty folder: rename(2) cannot replace it.
  fs::create_directories(dir.path() / "target" / "inside");
  const std::string path = dir.file("target");
  const std::string msg = input_error([&] { write_file_atomically(path, "text"); });
  EXPECT_TRUE(contains(msg, path)) << msg;
  EXPECT_TRUE(fs::is_directory(dir.path() / "target" / "inside"));
  EXPECT_EQ(dir.listing(), std::vector<std::string>{"target"});
}

TEST(AtomicWrite, FailedWriteKeepsTheOldFile) {
  TempDir dir("taut_plan_file");
  const std::string path = dir.write("plan.json", "old contents\n");
  // Cap the file size so that write(2) fails half-way (EFBIG), whoever runs the test.
  rlimit saved{};
  ASSERT_EQ(::getrlimit(RLIMIT_FSIZE, &saved), 0);
  const auto old_handler = std::signal(SIGXFSZ, SIG_IGN);
  rlimit small = saved;
  small.rlim_cur = 64;
  ASSERT_EQ(::setrlimit(RLIMIT_FSIZE, &small), 0);
  std::string msg;
  try {
    write_file_atomically(path, std::string(10000, 'x'));
  } catch (const Error& e) {
    msg = e.what();
    EXPECT_EQ(e.code(), Code::InputError);
  }
  ::setrlimit(RLIMIT_FSIZE, &saved);
  std::signal(SIGXFSZ, old_handler);
  EXPECT_TRUE(contains(msg, path)) << msg;
  EXPECT_EQ(slurp(path), "old contents\n");
  EXPECT_EQ(dir.listing(), std::vector<std::string>{"plan.json"});
}

TEST(AtomicWrite, ReadOnlyFolderKeepsTheOldFile) {
  TempDir dir("taut_plan_file");
  const std::string path = dir.write("plan.json", "old contents\n");
  fs::permissions(dir.path(), fs::perms::owner_read | fs::perms::owner_exec);
  // Whether writing fails depends on who runs the test (root ignores the
  // mode); either way the file is whole afterwards.
  std::string msg;
  bool wrote = false;
  try {
    write_file_atomically(path, "new contents\n");
    wrote = true;
  } catch (const Error& e) {
    msg = e.what();
  }
  fs::permissions(dir.path(), fs::perms::owner_all);
  if (wrote) {
    EXPECT_EQ(slurp(path), "new contents\n");
  } else {
    EXPECT_TRUE(contains(msg, path)) << msg;
    EXPECT_EQ(slurp(path), "old contents\n");
  }
  EXPECT_EQ(dir.listing(), std::vector<std::string>{"plan.json"});
}

TEST(AtomicWrite, RelativePathAndFileMode) {
  TempDir dir("taut_plan_file");
  const auto cwd = fs::current_path();
  fs::current_path(dir.path());
  write_file_atomically("here.txt", "abc");
  fs::current_path(cwd);
  EXPECT_EQ(slurp(dir.file("here.txt")), "abc");
  // Created like any new file (mode 0666 minus the umask), not 0600.
  const mode_t mask = ::umask(0);
  ::umask(mask);
  const auto perms = fs::status(dir.file("here.txt")).permissions();
  EXPECT_EQ(static_cast<unsigned>(perms), 0666u & ~static_cast<unsigned>(mask));
}

// ---- the map a plan was made on ------------------------------------------------

namespace {

// A 7 x 4 map (not square) with a wall cell at (5, 1).
Grid walled_grid() {
  Grid g(7, 4);
  g.set_blocked(5, 1, true);
  return g;
}

}  // namespace

TEST(PlanMap, HashIsWrittenAndReadBack) {
  TempDir dir("taut_plan_file");
  PlanFile p = sample_plan();
  p.map_hash = map_hash(walled_grid());
  EXPECT_EQ(p.map_hash.rfind("fnv1a64:", 0), 0u) << p.map_hash;
  EXPECT_EQ(p.map_hash.size(), 8u + 16u) << p.map_hash;
  EXPECT_EQ(nlohmann::json::parse(plan_to_json(p))["map_hash"], p.map_hash);
  write_plan_file(p, dir.file("plan.json"));
  EXPECT_EQ(read_plan_file(dir.file("plan.json")).map_hash, p.map_hash);
  // A file without a hash (as older versions wrote) still reads, with none.
  EXPECT_EQ(read_plan_file(kFixtures + "two_agents.plan.json").map_hash, "");
  EXPECT_TRUE(contains(input_error([&] { read_plan_file(dir.write("h.json", edited("\"width\"", "\"map_hash\": 5, \"width\""))); }),
                       "map_hash: expected a string"));
}

TEST(PlanMap, HashTellsApartMapsOfOneSizeAndNotTheirSources) {
  const Grid a = walled_grid();
  Grid b = walled_grid();
  EXPECT_EQ(map_hash(a), map_hash(b));
  b.name = "another name";  // names do not count, cells do
  EXPECT_EQ(map_hash(a), map_hash(b));
  b.set_blocked(5, 1, false);
  b.set_blocked(1, 1, true);  // one wall moved
  EXPECT_NE(map_hash(a), map_hash(b));
  Grid c(4, 7);  // the transposed size with the transposed wall
  c.set_blocked(1, 5, true);
  EXPECT_NE(map_hash(a), map_hash(c));
}

TEST(PlanMap, ADifferentMapIsRefusedWithBothHashes) {
  const Grid made_on = walled_grid();
  Grid other = walled_grid();
  other.set_blocked(0, 3, true);
  const std::string hash = map_hash(made_on);
  EXPECT_NO_THROW(check_plan_map("p.json", 7, 4, hash, made_on, "m.map"));
  const std::string msg = input_error([&] { check_plan_map("p.json", 7, 4, hash, other, "m.map"); });
  EXPECT_EQ(msg.rfind("p.json: map m.map differs from the one the plan was made on (hash " + hash, 0), 0u) << msg;
  EXPECT_TRUE(contains(msg, map_hash(other))) << msg;
  // No hash recorded (an older file): only the size is checked.
  EXPECT_NO_THROW(check_plan_map("p.json", 7, 4, "", other, "m.map"));
  EXPECT_TRUE(contains(input_error([&] { check_plan_map("p.json", 4, 7, "", other, "m.map"); }),
                       "plan is for a 4x7 map, m.map is 7x4"));
}

TEST(PlanFile, SyntaxErrorsCarryNoLibraryText) {
  TempDir dir("taut_plan_file");
  for (const std::string& text : {edited("\"version\": 1", "\"version\" 1"), edited("\"agents\"", "agents"),
                                  slurp(kFixtures + "two_agents.plan.json").substr(0, 90)}) {
    const std::string path = dir.write("bad.json", text);
    const std::string msg = input_error([&] { read_plan_file(path); });
    EXPECT_EQ(msg.rfind(path + ":", 0), 0u) << msg;
    EXPECT_TRUE(contains(msg, "invalid JSON")) << msg;
    EXPECT_FALSE(contains(msg, "json.exception")) << msg;
    EXPECT_FALSE(contains(msg, "parse error at")) << msg;
    EXPECT_EQ(msg.find('\n'), std::string::npos) << msg;
  }
}
