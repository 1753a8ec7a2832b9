// Breakdowns: a broken-down agent's task is served by another, it rejoins
// when it recovers, a breakdown posted during the run applies at the next
// step; bad events; the [runner] keys of the execution layer.
#include <gtest/gtest.h>

#include <cstdint>
#include <thread>

#include "../common/execution_helpers.hpp"
#include "../common/io_helpers.hpp"
#include "taut/runtime/lifelong_config.hpp"

namespace taut {
namespace {

using namespace test_support;

// The lowest-numbered free agent that is not busy takes each task.
class FirstFree : public TaskAssigner {
 public:
  Status assign(const AssignmentView& v, std::vector<std::int32_t>& agent_of) override {
    agent_of.assign(v.tasks.size(), -1);
    std::vector<std::uint8_t> taken(v.busy.begin(), v.busy.end());
    for (std::size_t j = 0; j < v.tasks.size(); ++j)
      for (std::size_t i = 0; i < taken.size(); ++i)
        if (!taken[i]) {
          agent_of[j] = std::int32_t(i);
          taken[i] = 1;
          break;
        }
    return Status::success();
  }
};

const char* kYard = "type octile\nheight 4\nwidth 11\nmap\n...........\n...........\n...........\n...........\n";

Trial breakdown(std::int32_t duration, std::vector<Task> extra) {
  Trial r = fleet(kYard, {{0, 0}, {0, 3}});
  std::vector<Task> tasks = {{0, 0, {r.grid.id(10, 1)}}};
  for (Task& t : extra) tasks.push_back(t);
  ScriptedSource source(tasks);
  FirstFree assigner;
  Pipeline p = Pipeline::from_string(test_support::pipeline_toml(8, true), "test.toml", registry());
  Runner runner(p, r.grid, source, assigner, RunnerOptions{});
  FloorEvent fail;
  fail.kind = FloorEvent::Kind::Fail;
  fail.step = 2;
  fail.agent = 0;
  fail.duration = duration;
  runner.set_events({fail});
  r.status = runner.run(r.agents, r.starts, 60, 0, Deadline::never(), r.rec, r.stats);
  return r;
}

TEST(Execution, ABrokenDownAgentsTaskIsReassignedAndFinishedByAnother) {
  Trial r = breakdown(-1, {});
  ASSERT_TRUE(r.status.ok()) << r.status.describe();
  EXPECT_EQ(r.stats.breakdowns, 1);
  EXPECT_EQ(r.stats.tasks_finished, 1);
  EXPECT_TRUE(r.executed_valid());
  // Agent 1 reached the errand; agent 0 stopped within a window of its
  // breakdown and never moved again.
  bool reached = false;
  for (const auto& p : r.rec.positions) reached |= p[1] == r.grid.id(10, 1);
  EXPECT_TRUE(reached);
  const CellId stopped = r.rec.positions[2 + 5][0];
  EXPECT_NE(stopped, r.grid.id(10, 1));
  for (std::size_t k = 2 + 5; k < r.rec.positions.size(); ++k) EXPECT_EQ(r.rec.positions[k][0], stopped) << k;
}

TEST(Execution, AnAgentRejoinsWhenItRecovers) {
  // Down for 10 steps from step 2; a task released at step 30 goes to the
  // lowest-numbered free agent: agent 0 again, which serves it.
  Trial probe = fleet(kYard, {{0, 0}});
  Task later{0, 30, {probe.grid.id(5, 3)}};
  Trial r = breakdown(10, {later});
  ASSERT_TRUE(r.status.ok()) << r.status.describe();
  EXPECT_EQ(r.stats.breakdowns, 1);
  EXPECT_EQ(r.stats.tasks_finished, 2);
  bool back = false;
  for (const auto& p : r.rec.positions) back |= p[0] == r.grid.id(5, 3);
  EXPECT_TRUE(back);
  EXPECT_TRUE(r.executed_valid());
}

// Posts a breakdown of agent 0 from another thread after step 1.
struct Poster : Recorder {
  Runner* runner = nullptr;
  void on_step(const StepRecord& r) override {
    Recorder::on_step(r);
    if (r.step != 1) return;
    FloorEvent fail;
    fail.kind = FloorEvent::Kind::Fail;
    fail.agent = 0;
    std::thread([&] { runner->post(fail); }).join();
  }
};

TEST(Execution, ABreakdownPostedDuringTheRunIsAppliedAtTheNextStep) {
  Trial r = fleet(kYard, {{0, 0}, {0, 3}});
  ScriptedSource source({{0, 0, {r.grid.id(10, 1)}}});
  FirstFree assigner;
  Pipeline p = Pipeline::from_string(test_support::pipeline_toml(8, true), "test.toml", registry());
  Runner runner(p, r.grid, source, assigner, RunnerOptions{});
  Poster poster;
  poster.runner = &runner;
  r.status = runner.run(r.agents, r.starts, 60, 0, Deadline::never(), poster, r.stats);
  ASSERT_TRUE(r.status.ok()) << r.status.describe();
  EXPECT_EQ(r.stats.breakdowns, 1);
  EXPECT_EQ(r.stats.tasks_finished, 1);
  bool reached = false;
  for (const auto& q : poster.positions) reached |= q[1] == r.grid.id(10, 1);
  EXPECT_TRUE(reached) << "agent 1 should serve the broken-down agent's task";
  r.rec = poster;
  EXPECT_TRUE(r.executed_valid());
}

TEST(Execution, ABreakdownOfAnAgentThatDoesNotExistIsAnInputError) {
  Trial r = fleet(kYard, {{0, 0}});
  ScriptedSource source({});
  FirstFree assigner;
  Pipeline p = Pipeline::from_string(test_support::pipeline_toml(8, true), "test.toml", registry());
  Runner runner(p, r.grid, source, assigner, RunnerOptions{});
  FloorEvent fail;
  fail.kind = FloorEvent::Kind::Fail;
  fail.step = 1;
  fail.agent = 4;
  fail.line = 7;
  runner.set_events({fail});
  r.status = runner.run(r.agents, r.starts, 10, 0, Deadline::never(), r.rec, r.stats);
  EXPECT_EQ(r.status.code, Code::InputError);
  EXPECT_NE(r.status.message.find("line 7"), std::string::npos) << r.status.message;
}

TEST(Execution, RunnerKeysOfTheExecutionLayer) {
  test_support::TempDir dir("taut_exec_keys");
  auto config = [&](const std::string& runner) {
    return dir.write("c.toml", "[runner]\n" + runner + "[tasks]\ntype = \"random\"\n[assigner]\ntype = \"greedy\"\n" +
                                   test_support::pipeline_toml(8, false));
  };
  const LifelongConfig c =
      load_lifelong_config(config("max_lag = 3\nhold_laggards = false\nreplan_after_delay = true\n"
                                  "plan_around_held = false\n"),
                           registry());
  EXPECT_EQ(c.runner.max_lag, 3);
  EXPECT_FALSE(c.runner.hold_laggards);
  EXPECT_FALSE(c.runner.plan_around_held);
  EXPECT_TRUE(RunnerOptions{}.plan_around_held);
  EXPECT_TRUE(c.runner.replan_after_delay);
  for (const char* bad : {"max_lag = -1\n", "max_lag = 4294967296\n"}) {
    try {
      load_lifelong_config(config(bad), registry());
      ADD_FAILURE() << bad;
    } catch (const Error& e) {
      EXPECT_EQ(e.code(), Code::ConfigError) << bad;
      EXPECT_NE(std::string(e.what()).find("max_lag"), std::string::npos) << e.what();
    }
  }
}

}  // namespace
}  // namespace taut
