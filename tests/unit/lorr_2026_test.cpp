// The fields LoRR added in 2026: read, checked, and never ignored silently.
#include <gtest/gtest.h>

#include "common/io_helpers.hpp"
#include "taut/io/lorr.hpp"

namespace taut {
namespace {

using test_support::TempDir;

std::string problem(const std::string& extra) {
  return "{\n  \"mapFile\": \"m.map\",\n  \"agentFile\": \"a.agents\",\n  \"teamSize\": 3,\n"
         "  \"taskFile\": \"t.tasks\",\n  \"numTasksReveal\": 1.5" +
         extra + "\n}\n";
}

const char* kDelays =
    ",\n  \"version\": \"2026 LoRR\",\n  \"agentCounter\": 3,\n  \"agentSize\": 1.0,\n  \"delayConfig\": {\n"
    "    \"seed\": 4,\n    \"minDelay\": 2,\n    \"maxDelay\": 8,\n    \"eventModel\": \"poisson\",\n"
    "    \"pDelay\": 0.003,\n    \"durationModel\": \"gaussian\",\n    \"gaussMeanRatio\": 0.5,\n"
    "    \"gaussStdRatio\": 0.22\n  }";

TEST(Lorr2026, ReadsEveryField) {
  TempDir dir("lorr2026");
  const LorrProblem p = read_lorr_problem(dir.write("p.json", problem(kDelays)));
  EXPECT_EQ(p.version, "2026 LoRR");
  EXPECT_EQ(p.agent_counter, 3);
  EXPECT_DOUBLE_EQ(p.agent_size, 1.0);
  ASSERT_TRUE(p.delays.has_value());
  EXPECT_EQ(p.delays->seed, 4u);
  EXPECT_EQ(p.delays->min_delay, 2);
  EXPECT_EQ(p.delays->max_delay, 8);
  EXPECT_EQ(p.delays->events, LorrDelayConfig::Events::Poisson);
  EXPECT_DOUBLE_EQ(p.delays->p_delay, 0.003);
  EXPECT_EQ(p.delays->durations, LorrDelayConfig::Durations::Gaussian);
  EXPECT_DOUBLE_EQ(p.delays->gauss_mean_ratio, 0.5);
  EXPECT_DOUBLE_EQ(p.delays->gauss_std_ratio, 0.22);
  // agentSize and agentCounter are modelled differently: said once each.
  ASSERT_EQ(p.notes.size(), 2u);
  EXPECT_NE(p.notes[0].find("agentSize"), std::string::npos);
  EXPECT_NE(p.notes[1].find("agentCounter 3"), std::string::npos);
}

TEST(Lorr2026, A2024ProblemHasNoDelaysAndOneTickPerStep) {
  TempDir dir("lorr2026");
  const LorrProblem p = read_lorr_problem(dir.write("p.json", problem(",\n  \"version\": \"2024 LoRR\"")));
  EXPECT_FALSE(p.delays.has_value());
  EXPECT_EQ(p.agent_counter, 1);
  EXPECT_TRUE(p.notes.empty());
}

TEST(Lorr2026, AgentCounterDefaultsToTheFormatsTenWithDelays) {
  TempDir dir("lorr2026");
  std::string d = kDelays;
  d.erase(d.find(",\n  \"agentCounter\": 3"), std::string(",\n  \"agentCounter\": 3").size());
  EXPECT_EQ(read_lorr_problem(dir.write("p.json", problem(d))).agent_counter, 10);
}

TEST(Lorr2026, UnknownTopLevelFieldsAreSaidNotIgnoredSilently) {
  TempDir dir("lorr2026");
  const LorrProblem p = read_lorr_problem(dir.write("p.json", problem(",\n  \"speed\": 2")));
  ASSERT_EQ(p.notes.size(), 1u);
  EXPECT_NE(p.notes[0].find(":7: unknown field \"speed\""), std::string::npos) << p.notes[0];
}

TEST(Lorr2026, BadFieldsAreOneLineWithFileAndLine) {
  TempDir dir("lorr2026");
  struct Case {
    std::string from, to, says;
    int line;
  };
  const Case cases[] = {
      {"\"maxDelay\": 8", "\"maxDelay\": 1", "minDelay 2 is more than maxDelay 1", 13},
      {"\"minDelay\": 2", "\"minDelay\": 0", "\"minDelay\" must be in [1, ", 12},
      {"\"poisson\"", "\"normal\"", "\"eventModel\" must be \"bernoulli\" or \"poisson\", got \"normal\"", 14},
      {"\"gaussian\"", "\"exponential\"", "\"durationModel\" must be \"uniform\" or \"gaussian\"", 16},
      {"\"pDelay\": 0.003", "\"pDelay\": 1.5", "\"pDelay\" must be in [0, 1]", 15},
      {"\"gaussMeanRatio\": 0.5", "\"gaussMeanRatio\": -0.5", "\"gaussMeanRatio\" must be in [0, 1]", 17},
      {"\"gaussStdRatio\": 0.22", "\"gaussStdRatio\": \"wide\"", "\"gaussStdRatio\" must be a number", 18},
      {"\"agentSize\": 1.0", "\"agentSize\": 2.5", "taut's robots fit inside one cell", 9},
      {"\"agentSize\": 1.0", "\"agentSize\": 0", "\"agentSize\" must be more than 0", 9},
      {"\"agentCounter\": 3", "\"agentCounter\": 4294967299", "\"agentCounter\" must be at most 1000000", 8},
      {"\"seed\": 4", "\"sead\": 4", "delayConfig: unknown field \"sead\"", 11},
      {"\"maxDelay\": 8,", "", "delayConfig: missing field \"maxDelay\"", 10},
  };
  for (const Case& c : cases) {
    std::string text = problem(kDelays);
    const std::size_t at = text.find(c.from);
    ASSERT_NE(at, std::string::npos) << c.from;
    text.replace(at, c.from.size(), c.to);
    const auto path = dir.write("p.json", text);
    const std::string msg = test_support::input_error([&] { read_lorr_problem(path); });
    EXPECT_NE(msg.find(c.says), std::string::npos) << c.to << " -> " << msg;
    EXPECT_NE(msg.find(path + ":" + std::to_string(c.line) + ": "), std::string::npos) << c.to << " -> " << msg;
  }
}

}  // namespace
}  // namespace taut
