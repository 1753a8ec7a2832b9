// Pipelines from TOML: error positions, stage order, plugin failures, and the
// rule that a plan failing validation is never reported solved.
#include "taut/runtime/pipeline.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <regex>

#include "common/io_helpers.hpp"

namespace {

const std::string kHeader = std::string("[pipeline]\nplugin_path = [\"") + TAUT_MOCK_PLUGIN_DIR + "\"]\n";

taut::Pipeline make(const std::string& body) {
  static taut::Registry registry;  // modules stay loaded for the whole test program
  return taut::Pipeline::from_string(body, "test.toml", registry);
}

// The error `body` raises: code and message.
std::pair<taut::Code, std::string> error_of(const std::string& body) {
  try {
    make(body);
  } catch (const taut::Error& e) {
    return {e.code(), e.what()};
  }
  return {taut::Code::Ok, ""};
}

TEST(PipelineConfig, SyntaxErrorNamesFileLineAndColumn) {
  auto [code, msg] = error_of(kHeader + "stages = [\"generator\"]\n\n[generator\ntype = \"mock_line\"\n");
  EXPECT_EQ(code, taut::Code::ConfigError);
  EXPECT_TRUE(std::regex_search(msg, std::regex("^test\\.toml:5:\\d+: "))) << msg;
}

TEST(PipelineConfig, UnknownPluginKeyIsReportedWhereItStands) {
  auto [code, msg] = error_of(kHeader +
                              "stages = [\"generator\"]\n\n[generator]\ntype = \"mock_line\"\n"
                              "fail_in = \"\"\nconectivity = 8\n");
  EXPECT_EQ(code, taut::Code::ConfigError);
  EXPECT_TRUE(std::regex_search(msg, std::regex("^test\\.toml:8:1: generator\\.conectivity: unknown key")))
      << msg;
}

TEST(PipelineConfig, UnknownPipelineKeyAndWrongTypes) {
  auto [c1, m1] = error_of(kHeader + "stages = [\"generator\"]\nradios = 0.3\n[generator]\ntype = \"mock_line\"\n");
  EXPECT_EQ(c1, taut::Code::ConfigError);
  EXPECT_TRUE(std::regex_search(m1, std::regex("^test\\.toml:4:1: pipeline\\.radios: unknown key"))) << m1;
  auto [c2, m2] = error_of(kHeader + "stages = [\"generator\"]\nradius = \"big\"\n[generator]\ntype = \"mock_line\"\n");
  EXPECT_EQ(c2, taut::Code::ConfigError);
  EXPECT_TRUE(std::regex_search(m2, std::regex("^test\\.toml:4:\\d+: pipeline\\.radius: must be a number"))) << m2;
  auto [c3, m3] = error_of(kHeader + "stages = [\"generator\"]\nradius = 0.5\n[generator]\ntype = \"mock_line\"\n");
  EXPECT_EQ(c3, taut::Code::ConfigError);
  EXPECT_NE(m3.find("must be in (0, 0.5)"), std::string::npos) << m3;
}

TEST(PipelineConfig, StructuralErrors) {
  EXPECT_EQ(error_of("[generator]\ntype = \"mock_line\"\n").first, taut::Code::ConfigError);
  auto [c1, m1] = error_of(kHeader + "stages = [\"generator\"]\n[generator]\ntype = \"mock_line\"\n[smoother]\ntype = \"x\"\n");
  EXPECT_EQ(c1, taut::Code::ConfigError);
  EXPECT_TRUE(std::regex_search(m1, std::regex("^test\\.toml:6:\\d+: \\[smoother\\] is not a stage"))) << m1;
  auto [c2, m2] = error_of(kHeader + "stages = [\"generator\", \"missing\"]\n[generator]\ntype = \"mock_line\"\n");
  EXPECT_EQ(c2, taut::Code::ConfigError);
  EXPECT_NE(m2.find("no [missing] table"), std::string::npos) << m2;
  auto [c3, m3] = error_of(kHeader + "stages = [\"generator\"]\n[generator]\nkind = 1\n");
  EXPECT_EQ(c3, taut::Code::ConfigError);
  EXPECT_TRUE(std::regex_search(
      m3, std::regex("^test\\.toml:4:\\d+: generator\\.type: every stage needs type = ")))
      << m3;
}

TEST(PipelineConfig, LogLevelsIncludingCriticalAndTheMessageListsThemAll) {
  for (const char* level : {"trace", "debug", "info", "warn", "error", "critical", "off"}) {
    auto [code, msg] = error_of(kHeader + "stages = [\"g\"]\nlog_level = \"" + level +
                                "\"\n[g]\ntype = \"mock_line\"\nlog_level = \"" + level + "\"\n");
    EXPECT_EQ(code, taut::Code::Ok) << level << ": " << msg;
  }
  auto [code, msg] = error_of(kHeader + "stages = [\"g\"]\n[g]\ntype = \"mock_line\"\nlog_level = \"loud\"\n");
  EXPECT_EQ(code, taut::Code::ConfigError);
  EXPECT_TRUE(std::regex_search(msg, std::regex("^test\\.toml:6:1: g\\.log_level: must be one of trace, "
                                                "debug, info, warn, error, critical, off$")))
      << msg;
}

TEST(PipelineConfig, AMissingPluginPathFolderIsAConfigError) {
  auto [code, msg] = error_of("[pipeline]\nplugin_path = [\"no/such/folder\"]\nstages = [\"g\"]\n"
                              "[g]\ntype = \"mock_line\"\n");
  EXPECT_EQ(code, taut::Code::ConfigError);
  EXPECT_TRUE(std::regex_search(msg, std::regex("^test\\.toml:2:1: pipeline\\.plugin_path: 'no/such/folder' "
                                                "is not a folder")))
      << msg;
}

TEST(PipelineConfig, PluginPathIsRelativeToTheConfigFile) {
  // dir/cfg/p.toml says plugin_path = ["../plugins"]: dir/plugins holds a
  // copy of a mock plugin; ../plugins from the working folder holds nothing.
  const taut::test_support::TempDir dir("taut_pipeline");
  ASSERT_FALSE(std::filesystem::exists("../plugins/taut_mock_good.so"));
  std::filesystem::create_directories(dir.path() / "plugins");
  std::filesystem::create_directories(dir.path() / "cfg");
  std::filesystem::copy_file(std::string(TAUT_MOCK_PLUGIN_DIR) + "/taut_mock_good.so",
                             dir.path() / "plugins" / "taut_mock_good.so");
  const std::string cfg = dir.write("cfg/p.toml", "[pipeline]\nplugin_path = [\"../plugins\"]\n"
                                                  "stages = [\"g\"]\n[g]\ntype = \"mock_line\"\n");
  taut::Registry registry;
  taut::Pipeline p = taut::Pipeline::from_file(cfg, registry);
  EXPECT_EQ(p.stage_ids().back(), "g");
  ASSERT_NE(registry.find("mock_line"), nullptr);
  EXPECT_NE(registry.find("mock_line")->file.find(dir.path().string()), std::string::npos);
}

TEST(PipelineConfig, ADirectoryIsNotAConfig) {
  const taut::test_support::TempDir dir("taut_pipeline");
  taut::Registry registry;
  try {
    taut::Pipeline::from_file(dir.path().string(), registry);
    ADD_FAILURE() << "no error";
  } catch (const taut::Error& e) {
    EXPECT_EQ(e.code(), taut::Code::ConfigError);
    EXPECT_EQ(std::string(e.what()), dir.path().string() + ": is a directory, not a pipeline file");
  }
}

TEST(PipelineConfig, UnknownPluginTypeIsAPluginErrorWithPosition) {
  auto [code, msg] = error_of(kHeader + "stages = [\"generator\"]\n\n[generator]\ntype = \"pibt9\"\n");
  EXPECT_EQ(code, taut::Code::PluginError);
  EXPECT_TRUE(std::regex_search(msg, std::regex("^test\\.toml:6:\\d+: generator: unknown plugin type 'pibt9'")))
      << msg;
}

TEST(PipelineConfig, StagesMustRunInKindOrder) {
  auto [code, msg] = error_of(kHeader +
                              "stages = [\"smoother\", \"generator\"]\n[smoother]\ntype = \"mock_bad_smoother\"\n"
                              "[generator]\ntype = \"mock_line\"\n");
  EXPECT_EQ(code, taut::Code::ConfigError);
  EXPECT_NE(msg.find("generator cannot come here"), std::string::npos) << msg;
  auto [c2, m2] = error_of(kHeader + "stages = [\"a\", \"b\"]\n[a]\ntype = \"mock_line\"\n[b]\ntype = \"mock_line\"\n");
  EXPECT_EQ(c2, taut::Code::ConfigError);
}

TEST(PipelineConfig, ThrowingConfigureIsAPluginError) {
  auto [code, msg] = error_of(kHeader + "stages = [\"g\"]\n[g]\ntype = \"mock_throwing\"\nfail_in = \"configure\"\n");
  EXPECT_EQ(code, taut::Code::PluginError);
  EXPECT_NE(msg.find("mock configure failure"), std::string::npos) << msg;
  EXPECT_NE(msg.find("test.toml:"), std::string::npos) << msg;
}

struct Instance {
  taut::Grid grid{7, 4};
  taut::Query query;
  Instance() {
    query.agents = {{0, 0.35}, {1, 0.35}};
    query.starts = {grid.id(0, 0), grid.id(0, 3)};
    query.goals = {grid.id(6, 0), grid.id(6, 3)};
  }
};

TEST(PipelineRun, SolvesValidatesAndTimesEachStage) {
  taut::Pipeline p = make(kHeader + "stages = [\"gen\"]\n[gen]\ntype = \"mock_line\"\n");
  Instance in;
  const taut::PipelineResult r = p.run(in.grid, in.query, taut::Deadline::never());
  ASSERT_TRUE(r.status.ok()) << r.status.describe();
  EXPECT_TRUE(r.solved);
  EXPECT_DOUBLE_EQ(r.stats.at("makespan"), 6.0);
  EXPECT_DOUBLE_EQ(r.stats.at("sum_of_costs"), 12.0);
  EXPECT_DOUBLE_EQ(r.stats.at("length"), 12.0);
  EXPECT_DOUBLE_EQ(r.stats.at("mock_steps"), 6.0);
  ASSERT_EQ(r.timings.size(), 2u);
  EXPECT_EQ(r.timings[0].stage, "gen");
  EXPECT_EQ(r.timings[1].stage, "validate");
}

TEST(PipelineRun, ThrowingGenerateNamesTheStage) {
  taut::Pipeline p = make(kHeader + "stages = [\"gen\"]\n[gen]\ntype = \"mock_throwing\"\nfail_in = \"generate\"\n");
  Instance in;
  const taut::PipelineResult r = p.run(in.grid, in.query, taut::Deadline::never());
  EXPECT_EQ(r.status.code, taut::Code::PluginError);
  EXPECT_EQ(r.status.stage, "gen");
  EXPECT_NE(r.status.message.find("mock generate failure"), std::string::npos);
  EXPECT_FALSE(r.solved);
}

TEST(PipelineRun, AStageThatMovesStartsIsRefused) {
  taut::Pipeline p = make(kHeader + "stages = [\"gen\", \"bad\"]\n[gen]\ntype = \"mock_line\"\n"
                                    "[bad]\ntype = \"mock_bad_smoother\"\n");
  Instance in;
  const taut::PipelineResult r = p.run(in.grid, in.query, taut::Deadline::never());
  EXPECT_EQ(r.status.code, taut::Code::PluginError);
  EXPECT_EQ(r.status.stage, "bad");
  EXPECT_FALSE(r.solved);
}

TEST(PipelineRun, ACollidingPlanIsNeverReportedSolved) {
  taut::Pipeline p = make(kHeader + "stages = [\"gen\", \"fix\"]\n[gen]\ntype = \"mock_line\"\n"
                                    "[fix]\ntype = \"mock_colliding_resolver\"\n");
  Instance in;
  const taut::PipelineResult r = p.run(in.grid, in.query, taut::Deadline::never());
  EXPECT_EQ(r.status.code, taut::Code::InvalidPlan) << r.status.describe();
  EXPECT_EQ(r.status.stage, "validate");
  EXPECT_FALSE(r.solved);
  EXPECT_FALSE(r.validation.conflicts.empty());
}

TEST(PipelineRun, AGeneratorClaimingGoalsItDidNotReachIsRefused) {
  taut::Pipeline p = make(kHeader + "stages = [\"gen\"]\n[gen]\ntype = \"mock_liar\"\n");
  Instance in;
  const taut::PipelineResult r = p.run(in.grid, in.query, taut::Deadline::never());
  EXPECT_EQ(r.status.code, taut::Code::PluginError) << r.status.describe();
  EXPECT_EQ(r.status.stage, "gen");
  EXPECT_FALSE(r.solved);
}

// A smoother or resolver that fails leaves trajectories nobody validated:
// never validated, never solved, the stage named, its code kept.
TEST(PipelineRun, AFailingSmootherOrResolverIsNeverValidated) {
  for (const char* type : {"mock_failing_smoother", "mock_failing_resolver"}) {
    taut::Pipeline p = make(kHeader + "stages = [\"gen\", \"late\"]\n[gen]\ntype = \"mock_line\"\n"
                                      "[late]\ntype = \"" + type + "\"\n");
    Instance in;
    const taut::PipelineResult r = p.run(in.grid, in.query, taut::Deadline::never());
    EXPECT_EQ(r.status.code, taut::Code::NoSolution) << type;
    EXPECT_EQ(r.status.stage, "late");
    EXPECT_FALSE(r.validated) << type;
    EXPECT_FALSE(r.solved) << type;
  }
}

TEST(PipelineRun, AGeneratorThatGivesUpLeavesAValidatedPartialPlan) {
  taut::Pipeline p = make(kHeader + "stages = [\"gen\"]\n[gen]\ntype = \"mock_line\"\nmax_steps = 2\n");
  Instance in;
  const taut::PipelineResult r = p.run(in.grid, in.query, taut::Deadline::never());
  EXPECT_EQ(r.status.code, taut::Code::NoSolution) << r.status.describe();
  EXPECT_TRUE(r.validated);
  EXPECT_FALSE(r.solved);
  EXPECT_DOUBLE_EQ(r.stats.at("makespan"), 2.0);
}

TEST(PipelineRun, ChainedSmoothersAndResolversRunInOrderOnEachOthersOutput) {
  taut::Pipeline p = make(kHeader +
                          "stages = [\"gen\", \"s1\", \"s2\", \"r1\", \"r2\"]\n[gen]\ntype = \"mock_line\"\n"
                          "[s1]\ntype = \"mock_chain_smoother\"\ntag = 1\n"
                          "[s2]\ntype = \"mock_chain_smoother\"\ntag = 2\n"
                          "[r1]\ntype = \"mock_chain_resolver\"\ntag = 3\n"
                          "[r2]\ntype = \"mock_chain_resolver\"\ntag = 4\n");
  Instance in;
  const taut::PipelineResult r = p.run(in.grid, in.query, taut::Deadline::never());
  ASSERT_TRUE(r.status.ok()) << r.status.describe();
  // Each instance ran once and keeps its own stats under its id (one plugin
  // type backs two instances); the stage timings give the order.
  for (const auto& [id, tag] : {std::pair{"s1", 1.0}, {"s2", 2.0}, {"r1", 3.0}, {"r2", 4.0}})
    EXPECT_DOUBLE_EQ(r.stats.at(std::string(id) + ".chain"), tag) << id;
  EXPECT_DOUBLE_EQ(r.stats.at("makespan"), 6.0 + 4.0);  // each saw the one before's waits
  ASSERT_EQ(r.timings.size(), 6u);
  EXPECT_EQ(r.timings[1].stage, "s1");
  EXPECT_EQ(r.timings[2].stage, "s2");
  EXPECT_EQ(r.timings[3].stage, "r1");
  EXPECT_EQ(r.timings[4].stage, "r2");
}

TEST(PipelineRun, TheTomlTimeLimitStopsTheRun) {
  taut::Pipeline p = make(kHeader + "stages = [\"gen\"]\ntime_limit = 1e-9\n[gen]\ntype = \"mock_line\"\n");
  Instance in;
  const taut::PipelineResult r = p.run(in.grid, in.query, p.deadline());
  EXPECT_EQ(r.status.code, taut::Code::Timeout) << r.status.describe();
  EXPECT_EQ(r.status.stage, "gen");
  EXPECT_FALSE(r.validated);
  try {
    p.build_graph({"maps/random-32-32-20.map"}, p.deadline());
    ADD_FAILURE() << "build_graph ignored the deadline";
  } catch (const taut::Error& e) {
    EXPECT_EQ(e.code(), taut::Code::Timeout) << e.what();
  }
}

TEST(PipelineRun, SetTimeLimitOverridesTheTomlInBothDirections) {
  Instance in;
  taut::Pipeline longer = make(kHeader + "stages = [\"gen\"]\ntime_limit = 1e-9\n[gen]\ntype = \"mock_line\"\n");
  longer.set_time_limit(60.0);
  EXPECT_TRUE(longer.run(in.grid, in.query, longer.deadline()).status.ok());
  EXPECT_EQ(longer.build_graph({"maps/random-32-32-20.map"}, longer.deadline()).width(), 32);
  taut::Pipeline shorter = make(kHeader + "stages = [\"gen\"]\ntime_limit = 60.0\n[gen]\ntype = \"mock_line\"\n");
  shorter.set_time_limit(1e-9);
  EXPECT_EQ(shorter.run(in.grid, in.query, shorter.deadline()).status.code, taut::Code::Timeout);
  for (double bad : {0.0, -1.0, std::nan("")})
    EXPECT_THROW(shorter.set_time_limit(bad), taut::Error) << bad;
  EXPECT_NO_THROW(shorter.set_time_limit(std::numeric_limits<double>::infinity()));
}

TEST(PipelineRun, ARaisedCancelFlagStopsTheRunAsCancelled) {
  taut::Pipeline p = make(kHeader + "stages = [\"gen\"]\n[gen]\ntype = \"mock_line\"\n");
  std::atomic<bool> cancel{true};
  Instance in;
  const taut::PipelineResult r = p.run(in.grid, in.query, p.deadline(&cancel));
  EXPECT_EQ(r.status.code, taut::Code::Cancelled) << r.status.describe();
  EXPECT_FALSE(r.validated);
  try {
    p.build_graph({"maps/random-32-32-20.map"}, p.deadline(&cancel));
    ADD_FAILURE() << "build_graph ignored the cancel flag";
  } catch (const taut::Error& e) {
    EXPECT_EQ(e.code(), taut::Code::Cancelled) << e.what();
  }
}

TEST(PipelineRun, BadQueryIsAnInputError) {
  taut::Pipeline p = make(kHeader + "stages = [\"gen\"]\n[gen]\ntype = \"mock_line\"\n");
  Instance in;
  in.query.goals[1] = in.query.goals[0];
  const taut::PipelineResult r = p.run(in.grid, in.query, taut::Deadline::never());
  EXPECT_EQ(r.status.code, taut::Code::InputError);
  EXPECT_NE(r.status.message.find("agent 1"), std::string::npos) << r.status.message;
}

}  // namespace

// ------------------------------------------------- one stage loop for both

namespace window {

// The instance as a window of `horizon` steps.
taut::Query windowed(const Instance& in, int horizon) {
  taut::Query q = in.query;
  q.horizon = horizon;
  return q;
}

}  // namespace window

TEST(PipelineStages, AStageThatReturnsPastTheDeadlineStopsTheNextInRunsAndWindows) {
  taut::Pipeline p = make(kHeader + "stages = [\"gen\", \"s1\"]\n[gen]\ntype = \"mock_line\"\n"
                                    "outlast_deadline = true\n[s1]\ntype = \"mock_chain_smoother\"\n");
  Instance in;
  const taut::PipelineResult whole = p.run(in.grid, in.query, taut::Deadline::in_seconds(0.02));
  EXPECT_EQ(whole.status.code, taut::Code::Timeout) << whole.status.describe();
  EXPECT_EQ(whole.status.stage, "s1");
  const taut::PipelineResult w =
      p.run_window(in.grid, window::windowed(in, 8), 4, taut::Deadline::in_seconds(0.02));
  EXPECT_EQ(w.status.code, taut::Code::Timeout) << w.status.describe();
  EXPECT_EQ(w.status.stage, "s1");
  EXPECT_FALSE(w.solved);
  ASSERT_EQ(w.timings.size(), 1u);  // s1 never ran
  EXPECT_EQ(w.stats.count("chain"), 0u);
}

TEST(PipelineStages, TheValidatorHonoursTheDeadlineToo) {
  // The only stage returns past the deadline: the validator, the last stage,
  // does not run, and the run is not solved.
  taut::Pipeline p = make(kHeader + "stages = [\"gen\"]\n[gen]\ntype = \"mock_line\"\noutlast_deadline = true\n");
  Instance in;
  std::atomic<bool> cancel{false};
  for (bool is_window : {false, true}) {
    const taut::PipelineResult r =
        is_window ? p.run_window(in.grid, window::windowed(in, 8), 4, taut::Deadline::in_seconds(0.02))
                  : p.run(in.grid, in.query, taut::Deadline::in_seconds(0.02, &cancel));
    EXPECT_EQ(r.status.code, taut::Code::Timeout) << r.status.describe();
    EXPECT_EQ(r.status.stage, "validate");
    EXPECT_FALSE(r.solved);
    EXPECT_FALSE(r.validated);
  }
}

TEST(PipelineStages, StageStatsInAWindowArePrefixedPerInstance) {
  taut::Pipeline p = make(kHeader + "stages = [\"gen\", \"s1\", \"s2\"]\n[gen]\ntype = \"mock_line\"\n"
                                    "[s1]\ntype = \"mock_chain_smoother\"\ntag = 1\n"
                                    "[s2]\ntype = \"mock_chain_smoother\"\ntag = 2\n");
  Instance in;
  const taut::PipelineResult r = p.run_window(in.grid, window::windowed(in, 8), 4, taut::Deadline::never());
  ASSERT_TRUE(r.status.ok()) << r.status.describe();
  EXPECT_TRUE(r.solved);
  EXPECT_DOUBLE_EQ(r.stats.at("s1.chain"), 1.0);
  EXPECT_DOUBLE_EQ(r.stats.at("s2.chain"), 2.0);
  EXPECT_EQ(r.stats.count("chain"), 0u);
  EXPECT_DOUBLE_EQ(r.stats.at("mock_steps"), 8.0);  // one generator: its own names
  EXPECT_EQ(r.raw.steps(), 4);
}

TEST(PipelineStages, AWindowPlansExactlyItsHorizon) {
  taut::Pipeline p = make(kHeader + "stages = [\"gen\"]\n[gen]\ntype = \"mock_line\"\nfail_in = \"short_window\"\n");
  Instance in;
  // Seven steps for a window of eight, of which four are kept: still refused.
  const taut::PipelineResult r = p.run_window(in.grid, window::windowed(in, 8), 4, taut::Deadline::never());
  EXPECT_EQ(r.status.code, taut::Code::PluginError) << r.status.describe();
  EXPECT_EQ(r.status.stage, "gen");
  EXPECT_NE(r.status.message.find("exactly its horizon"), std::string::npos) << r.status.message;
}

TEST(PipelineStages, AWindowChecksConfigurationSizesBeforeTheCut) {
  taut::Pipeline p = make(kHeader + "stages = [\"gen\"]\n[gen]\ntype = \"mock_line\"\nfail_in = \"sizes\"\n");
  Instance in;
  bool cut_ran = false;
  const taut::PipelineResult r =
      p.run_window(in.grid, window::windowed(in, 8), 4, taut::Deadline::never(), [&](const taut::DiscretePlan&) {
        cut_ran = true;  // a cut may read every agent of every configuration
        return 4;
      });
  EXPECT_EQ(r.status.code, taut::Code::PluginError) << r.status.describe();
  EXPECT_NE(r.status.message.find("cells for 2 agents"), std::string::npos) << r.status.message;
  EXPECT_FALSE(cut_ran);
}

// ------------------------------------------------------------------- lanes

TEST(PipelineLanes, EveryStageGetsTheLanesOfOneSetting) {
  taut::Pipeline p = make(kHeader + "stages = [\"gen\", \"s1\", \"s2\", \"r1\", \"r2\"]\n"
                                    "one_way_corridors = true\nlane_rows = 2\nlane_columns = 3\n"
                                    "[gen]\ntype = \"mock_line\"\n"
                                    "[s1]\ntype = \"mock_chain_smoother\"\n[s2]\ntype = \"mock_chain_smoother\"\n"
                                    "[r1]\ntype = \"mock_chain_resolver\"\n[r2]\ntype = \"mock_chain_resolver\"\n");
  EXPECT_EQ(p.settings().lanes.rows, 2);
  EXPECT_EQ(p.settings().lanes.columns, 3);
  Instance in;  // an open map: no corridor, nothing against a lane
  for (bool is_window : {false, true}) {
    const taut::PipelineResult r = is_window ? p.run_window(in.grid, window::windowed(in, 8), 8, taut::Deadline::never())
                                             : p.run(in.grid, in.query, taut::Deadline::never());
    ASSERT_TRUE(r.status.ok()) << r.status.describe();
    for (const char* key : {"mock_lanes", "s1.lanes", "s2.lanes", "r1.lanes", "r2.lanes"})
      EXPECT_DOUBLE_EQ(r.stats.at(key), 2003.0) << key << (is_window ? " in a window" : "");
  }
}

TEST(PipelineLanes, TheValidatorRefusesAMoveAgainstALane) {
  // Row 1 of a 9 x 3 map is a one-wide corridor (x = 1..7); bands of one
  // row make it westbound, and mock_line drives agent 0 east along it.
  taut::Grid g(9, 3);
  for (int x = 1; x <= 7; ++x) g.set_blocked(x, 0, true), g.set_blocked(x, 2, true);
  taut::Query q;
  q.agents = {{0, 0.35}};
  q.starts = {g.id(0, 1)};
  q.goals = {g.id(8, 1)};
  const std::string stages = "stages = [\"gen\"]\n[gen]\ntype = \"mock_line\"\n";
  const taut::PipelineResult free = make(kHeader + stages).run(g, q, taut::Deadline::never());
  EXPECT_TRUE(free.solved) << free.status.describe();
  const taut::PipelineResult r =
      make(kHeader + "one_way_corridors = true\n" + stages).run(g, q, taut::Deadline::never());
  EXPECT_EQ(r.status.code, taut::Code::InvalidPlan) << r.status.describe();
  EXPECT_EQ(r.status.stage, "validate");
  ASSERT_EQ(r.validation.lanes.size(), 1u);
  EXPECT_EQ(r.validation.lanes[0].cell, (taut::Cell{1, 1}));
  EXPECT_NE(r.status.message.find("against a one-way lane"), std::string::npos) << r.status.message;
  // Eastbound (corridor by corridor, the first row eastbound): solved.
  q.lanes = taut::Lanes::of(true, 0, 0);
  EXPECT_TRUE(make(kHeader + stages).run(g, q, taut::Deadline::never()).solved);
}

TEST(PipelineLanes, LaneKeysBelongToThePipelineTable) {
  auto [c1, m1] = error_of(kHeader + "stages = [\"g\"]\n[g]\ntype = \"mock_line\"\none_way_corridors = true\n");
  EXPECT_EQ(c1, taut::Code::ConfigError);
  EXPECT_NE(m1.find("test.toml:6:1"), std::string::npos) << m1;
  EXPECT_NE(m1.find("[pipeline]"), std::string::npos) << m1;
  auto [c2, m2] = error_of(kHeader + "stages = [\"g\"]\nlane_rows = 2\n[g]\ntype = \"mock_line\"\n");
  EXPECT_EQ(c2, taut::Code::ConfigError);
  EXPECT_NE(m2.find("needs one_way_corridors = true"), std::string::npos) << m2;
  auto [c3, m3] = error_of(kHeader + "stages = [\"g\"]\none_way_corridors = true\nlane_columns = -1\n"
                                     "[g]\ntype = \"mock_line\"\n");
  EXPECT_EQ(c3, taut::Code::ConfigError);
  EXPECT_NE(m3.find("lane_columns"), std::string::npos) << m3;
}
