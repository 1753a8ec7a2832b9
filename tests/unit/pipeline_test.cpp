// Pipelines from TOML: error positions, stage order, plugin failures, and the
// rule that a plan failing validation is never reported solved.
#include "taut/runtime/pipeline.hpp"

#include <gtest/gtest.h>

#include <regex>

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
  EXPECT_NE(m3.find("type"), std::string::npos);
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

TEST(PipelineRun, BadQueryIsAnInputError) {
  taut::Pipeline p = make(kHeader + "stages = [\"gen\"]\n[gen]\ntype = \"mock_line\"\n");
  Instance in;
  in.query.goals[1] = in.query.goals[0];
  const taut::PipelineResult r = p.run(in.grid, in.query, taut::Deadline::never());
  EXPECT_EQ(r.status.code, taut::Code::InputError);
  EXPECT_NE(r.status.message.find("agent 1"), std::string::npos) << r.status.message;
}

}  // namespace
