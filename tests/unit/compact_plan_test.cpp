// The compact plan file (taut run's output): read back whole, and every way a
// file can be cut or its header broken gives one line naming the file and
// where in it, with no text of the JSON library.
#include "taut/io/compact_plan.hpp"

#include <gtest/gtest.h>

#include <string>

#include "common/io_helpers.hpp"
#include "taut/core/status.hpp"

using namespace taut;
using namespace taut::test_support;

namespace {

// Two agents on a 6 x 4 map (not square), two windows of two steps each.
Grid six_by_four() {
  Grid g(6, 4);
  g.set_blocked(3, 0, true);
  return g;
}

std::string write_run(const TempDir& dir, const std::string& name) {
  const Grid grid = six_by_four();
  CompactPlanHeader h{"maps/six.map", 6, 4, {{4, 0.35}, {9, 0.25}}, {{0, 0}, {5, 3}}, map_hash(grid)};
  const std::string path = dir.file(name);
  CompactPlanWriter w(path, h);
  w.add_window(0.0, {Trajectory{{{0, 0, 0}, {1, 1, 0}, {2, 2, 0}}}, Trajectory{{{0, 5, 3}, {2, 5, 1}}}});
  w.add_window(2.0, {Trajectory{{{2, 2, 0}, {3, 2, 1}, {4.5, 2.5, 1.5}}}, Trajectory{{{2, 5, 1}}}});
  w.finish("{\"solved\":true,\"tasks_done\":3,\"timings_ms\":{\"total\":1.5}}");
  return path;
}

// The error's message, checked to be one line starting with `path`.
std::string one_line_error(const std::string& path) {
  const std::string msg = input_error([&] { read_compact_plan(path); });
  EXPECT_EQ(msg.rfind(path + ":", 0), 0u) << msg;
  EXPECT_EQ(msg.find('\n'), std::string::npos) << msg;
  EXPECT_FALSE(contains(msg, "json.exception")) << msg;
  EXPECT_FALSE(contains(msg, "parse error at")) << msg;
  EXPECT_FALSE(contains(msg, ".json")) << msg;  // no temporary file of another kind
  return msg;
}

// The file's text with its header line (line 2) replaced.
std::string with_header(const std::string& text, const std::string& header) {
  const std::size_t a = text.find('\n') + 1, b = text.find('\n', a);
  return text.substr(0, a) + header + text.substr(b);
}

}  // namespace

TEST(CompactPlan, ReadsBackTheWholeRun) {
  TempDir dir("taut_compact");
  const PlanFile p = read_compact_plan(write_run(dir, "run.tpc"));
  EXPECT_EQ(p.map, "maps/six.map");
  EXPECT_EQ(p.width, 6);
  EXPECT_EQ(p.height, 4);
  EXPECT_EQ(p.map_hash, map_hash(six_by_four()));
  ASSERT_EQ(p.agents.size(), 2u);
  EXPECT_EQ(p.agents[1].id, 9);
  EXPECT_EQ(p.starts[1], (Cell{5, 3}));
  // Windows joined without repeating the point where one ends and the next starts.
  ASSERT_EQ(p.trajectories[0].waypoints.size(), 5u);
  EXPECT_EQ(p.trajectories[0].waypoints[4].t, 4.5);
  EXPECT_EQ(p.goals[0], (Cell{3, 2}));  // ends at (2.5, 1.5): rounded to a cell
  EXPECT_EQ(p.goals[1], (Cell{5, 1}));
  EXPECT_TRUE(p.solved);
  EXPECT_EQ(p.stats.at("tasks_done"), 3.0);
  EXPECT_EQ(p.timings_ms.at("total"), 1.5);
}

TEST(CompactPlan, AFileWithoutAHashStillReads) {
  TempDir dir("taut_compact");
  const std::string text = slurp(write_run(dir, "run.tpc"));
  const std::string old = dir.write(
      "old.tpc", with_header(text, R"({"map":"six.map","width":6,"height":4,"agents":[{"id":4,"radius":0.35,)"
                                   R"("start":[0,0]},{"id":9,"radius":0.25,"start":[5,3]}]})"));
  const PlanFile p = read_compact_plan(old);
  EXPECT_EQ(p.map_hash, "");
  EXPECT_EQ(p.trajectories[1].waypoints.back().y, 1.0);
}

TEST(CompactPlan, ACutFileNamesItselfWhereverItIsCut) {
  TempDir dir("taut_compact");
  const std::string text = slurp(write_run(dir, "run.tpc"));
  for (std::size_t size = 1; size < text.size(); ++size) {
    const std::string cut = dir.write("cut.tpc", text.substr(0, size));
    SCOPED_TRACE("cut at byte " + std::to_string(size) + " of " + std::to_string(text.size()));
    if (size < std::string("taut-plan-compact 1\n").size()) {
      EXPECT_FALSE(is_compact_plan(cut));
      continue;
    }
    one_line_error(cut);
  }
  // Cut inside the statistics line: said so, with the file's name.
  const std::string in_stats = dir.write("stats.tpc", text.substr(0, text.size() - 8));
  EXPECT_TRUE(contains(one_line_error(in_stats), "cut short")) << one_line_error(in_stats);
}

TEST(CompactPlan, HeaderErrorsAreOneLineWithLineAndColumn) {
  TempDir dir("taut_compact");
  const std::string text = slurp(write_run(dir, "run.tpc"));
  struct Case {
    std::string header, says;
  };
  const std::vector<Case> cases{
      {R"({"map":"six.map","width":6,"height":4,"agents":[)", "invalid JSON"},
      {R"({"map":"six.map","width":"6","height":4,"agents":[]})", "width: expected an integer"},
      {R"({"map":"six.map","width":6,"height":4})", "missing \"agents\""},
      {R"({"width":6,"height":4,"agents":[]})", "missing \"map\""},
      {R"({"map":7,"width":6,"height":4,"agents":[]})", "map: expected a string"},
      {R"({"map":"m","width":6,"height":0,"agents":[]})", "is not positive"},
      {R"({"map":"m","width":6,"height":4,"agents":[{"id":1,"radius":"x","start":[0,0]}]})",
       "agents[0].radius: expected a number"},
      {R"({"map":"m","width":6,"height":4,"agents":[{"id":1,"radius":0.3,"start":[6,0]}]})",
       "agents[0].start: (6, 0) is outside the 6x4 map"},
      {R"({"map":"m","width":6,"height":4,"agents":[{"id":1,"radius":0.3,"start":[0,0]},)"
       R"({"id":1,"radius":0.3,"start":[1,0]}]})",
       "id 1 appears twice"},
      {R"({"map":"m","width":6,"height":4,"agents":[{"id":1,"radius":0.7,"start":[0,0]}]})", "outside (0, 0.5)"},
      {R"({"map":"m","width":6,"height":4,"agents":[{"id":1,"radius":0.3,"start":[0,0]}],"map":"n"})",
       "twice"},
      {"[1,2]", "expected a JSON object"},
  };
  for (const Case& c : cases) {
    const std::string path = dir.write("bad.tpc", with_header(text, c.header));
    const std::string msg = input_error([&] { CompactPlanReader r(path); });
    EXPECT_EQ(msg.rfind(path + ":2:", 0), 0u) << msg;  // line 2, then the column
    EXPECT_TRUE(contains(msg, c.says)) << msg << "\n  should say: " << c.says;
    EXPECT_EQ(msg.find('\n'), std::string::npos) << msg;
    EXPECT_FALSE(contains(msg, "json.exception")) << msg;
    EXPECT_FALSE(contains(msg, "parse error at")) << msg;
  }
}

TEST(CompactPlan, BadStatisticsNameTheirByteOffset) {
  TempDir dir("taut_compact");
  std::string text = slurp(write_run(dir, "run.tpc"));
  const std::size_t stats = text.rfind("S{") + 1;  // where the statistics line starts
  text.replace(text.size() - 2, 1, ",");  // {"solved":...} -> {...,
  const std::string path = dir.write("bad.tpc", text);
  const std::string msg = one_line_error(path);
  EXPECT_TRUE(contains(msg, path + ": byte ")) << msg;
  EXPECT_TRUE(contains(msg, "statistics: invalid JSON")) << msg;
  EXPECT_GE(std::stoul(msg.substr(msg.find("byte ") + 5)), stats) << msg;
}
