// taut run's report on its own (apps/run_report.cpp): the running totals
// agree with sums over every step, the summary's lines appear only when they
// mean something (the last 500 steps, tasks as the limit).
#include <gtest/gtest.h>

#include <vector>

#include "run_report.hpp"
#include "step_totals.hpp"

namespace {

using taut::StepRecord;
using taut::cli::RunReport;
using taut::cli::StepTotals;

// Step k of a run of `agents` agents: planning time, tasks and idle agents
// that vary with k, and `open` released tasks.
StepRecord record(std::int64_t k, const std::vector<taut::CellId>& positions, int idle, std::size_t open) {
  StepRecord r;
  r.step = k;
  r.planning_ms = double(k % 7) * 0.5;
  r.tasks_finished = int(k % 3);
  r.idle = idle;
  r.open = open;
  r.positions = &positions;
  return r;
}

TEST(StepTotals, AgreeWithSumsOverEveryStep) {
  const std::vector<taut::CellId> positions(5, 0);
  StepTotals totals;
  double ms = 0.0;
  std::int64_t tasks = 0, starved = 0;
  for (std::int64_t k = 0; k < 3001; ++k) {
    const int idle = int(k % 6);                // 0..5 of 5 agents (5: all idle)
    const std::size_t open = std::size_t(k % 4);
    const StepRecord r = record(k, positions, std::min(idle, 5), open);
    totals.add(r);
    ms += r.planning_ms;
    tasks += r.tasks_finished;
    // Open tasks beyond those the busy agents hold are waiting for an idle agent.
    const std::int64_t busy = 5 - r.idle, waiting = std::max<std::int64_t>(0, std::int64_t(open) - busy);
    starved += std::max<std::int64_t>(0, r.idle - waiting);
    ASSERT_DOUBLE_EQ(totals.planning_ms_mean(), ms / double(k + 1)) << k;
  }
  EXPECT_EQ(totals.steps(), 3001);
  EXPECT_EQ(totals.tasks_finished(), tasks);
  EXPECT_DOUBLE_EQ(totals.planning_ms(), ms);
  EXPECT_EQ(totals.starved_agent_steps(), starved);
  EXPECT_DOUBLE_EQ(totals.starved_fraction(), double(starved) / (3001.0 * 5.0));
}

TEST(StepTotals, IdleAgentsWithTasksWaitingAreNotStarved) {
  const std::vector<taut::CellId> positions(4, 0);
  StepTotals totals;
  totals.add(record(0, positions, 3, 1));  // one busy agent holds the one task: 3 starved
  totals.add(record(1, positions, 3, 4));  // 3 tasks waiting for the 3 idle agents: none starved
  totals.add(record(2, positions, 3, 2));  // 1 waiting: 2 starved
  EXPECT_EQ(totals.starved_agent_steps(), 5);
  EXPECT_DOUBLE_EQ(totals.starved_fraction(), 5.0 / 12.0);
}

// The report after `steps` steps of 4 agents, `idle` of them idle with no
// task open beyond the busy agents'.
std::string report_text(std::int64_t steps, int idle) {
  const std::vector<taut::CellId> positions(4, 0);
  RunReport report(nullptr, "", steps, /*quiet=*/true);
  taut::RunStats stats;
  for (std::int64_t k = 0; k < steps; ++k) {
    report.on_step(record(k, positions, idle, std::size_t(4 - idle)));
    stats.tasks_finished += k % 3;
  }
  stats.steps = steps;
  return report.text(report.summary(stats, 4), stats);
}

TEST(RunReport, TheLast500StepsLineNeedsMoreThan500Steps) {
  EXPECT_EQ(report_text(10, 0).find("last 500"), std::string::npos);
  EXPECT_EQ(report_text(500, 0).find("last 500"), std::string::npos);
  EXPECT_NE(report_text(501, 0).find("tasks per step: last 500 steps"), std::string::npos);
}

TEST(RunReport, SaysWhenTasksWereTheLimit) {
  EXPECT_EQ(report_text(50, 0).find("tasks were the limit"), std::string::npos);
  const std::string starved = report_text(50, 3);
  EXPECT_NE(starved.find("tasks were the limit: 75.00% of agent-steps idle with no task waiting"), std::string::npos)
      << starved;
}

}  // namespace
