// Not a test but a measurement, run by hand:
//   unit_execution_bench_test --gtest_also_run_disabled_tests
// Throughput and CPU per step on maps/warehouse-20-40-10-2-1.map under
// random delays (each agent each step with probability p, for 1..10 steps),
// for the execution policies of RunnerOptions, against the same seed without
// delays.
#include <gtest/gtest.h>

#include <cstdio>
#include <algorithm>
#include <cstdlib>

#include "../common/execution_helpers.hpp"
#include "taut/core/validator.hpp"
#include "taut/io/movingai.hpp"
#include "taut/plugin/task_assigner.hpp"
#include "taut/runtime/dependency_executor.hpp"

namespace taut {
namespace {

struct Quiet : RunObserver {};

TEST(ExecutionBench, DISABLED_WarehousePolicies) {
  const int agents = std::getenv("AGENTS") ? std::atoi(std::getenv("AGENTS")) : 150;
  const int steps = std::getenv("STEPS") ? std::atoi(std::getenv("STEPS")) : 500;
  const double p = std::getenv("P") ? std::atof(std::getenv("P")) : 0.01;
  const std::uint64_t seed = std::getenv("SEED") ? std::uint64_t(std::atoll(std::getenv("SEED"))) : 0;
  const std::string only = std::getenv("ONLY") ? std::getenv("ONLY") : "";
  const Grid grid = read_movingai_map("maps/warehouse-20-40-10-2-1.map");
  std::vector<CellId> free;
  for (CellId c = 0; c < CellId(grid.size()); ++c)
    if (grid.free(c)) free.push_back(c);
  std::vector<Agent> team;
  std::vector<CellId> starts;
  for (int i = 0; i < agents; ++i) {
    team.push_back({i, 0.35});
    starts.push_back(free[(std::size_t(i) * 7919 + seed * 131) % free.size()]);
  }
  struct Policy {
    const char* name;
    bool delays, hold, replan;
    int max_lag;
    bool unsafe = false;
  };
  for (const Policy& pol : {Policy{"no delays", false, true, false, 10}, Policy{"hold laggards", true, true, false, 10},
                            Policy{"hold laggards + replan after delay", true, true, true, 10},
                            Policy{"Hold laggards, max_lag 100", true, true, false, 100},
                            Policy{"Replan after delay, max_lag 100", true, true, true, 100},
                            Policy{"plan laggards ahead, max_lag 10", true, false, false, 10},
                            Policy{"plan laggards ahead, max_lag 1000", true, false, false, 1000},
                            Policy{"Unsafe: no dependencies, max_lag 100", true, true, false, 100, true}}) {
    if (!only.empty() && only.find(pol.name[0]) == std::string::npos) continue;
    Pipeline pipe = Pipeline::from_string(test_support::pipeline_toml(8, true), "bench.toml", test_support::registry());
    auto source = test_support::registry().create<TaskSource>("random");
    source->configure(Params::from_toml("rate = 100.0\nerrands = 2\n"));
    source->start({&grid, "", team.size(), seed});
    auto assigner = test_support::registry().create<TaskAssigner>("greedy");
    assigner->configure(Params());
    RunnerOptions o;
    o.hold_laggards = pol.hold;
    o.replan_after_delay = pol.replan;
    o.max_lag = pol.max_lag;
    o.escape_steps = 10;
    test_support::RandomDelays delays(seed + 1, p, 10);
    o.check_executed = !pol.unsafe;
    Runner runner(pipe, grid, *source, *assigner, o);
    DependencyExecutor unsafe(false);
    if (pol.unsafe) runner.set_executor(&unsafe);
    if (pol.delays) runner.set_delays(&delays);
    Quiet quiet;
    RunStats s;
    ASSERT_TRUE(runner.run(team, starts, steps, seed, Deadline::never(), quiet, s).ok());
    std::printf("%-36s tasks/step %.3f  cpu ms/step %.2f  delays %lld  delayed %lld  dependency waits %lld  replans %lld\n",
                pol.name, double(s.tasks_finished) / double(s.steps), s.cpu_ms / double(s.steps),
                (long long)s.delay_events, (long long)s.delayed_agent_steps, (long long)s.dependency_waits,
                (long long)s.replans);
  }
}

}  // namespace
}  // namespace taut

namespace taut {
namespace {

// The CPU of the window planned right after a breakdown (the planning grid
// changes: the generator's tables are rebuilt) against the run's median.
struct CpuSteps : RunObserver {
  std::vector<double> cpu;
  void on_step(const StepRecord& r) override { cpu.push_back(r.cpu_ms); }
};

TEST(ExecutionBench, DISABLED_BreakdownWindowCost) {
  const int agents = std::getenv("AGENTS") ? std::atoi(std::getenv("AGENTS")) : 150;
  const Grid grid = read_movingai_map("maps/warehouse-20-40-10-2-1.map");
  std::vector<CellId> free;
  for (CellId c = 0; c < CellId(grid.size()); ++c)
    if (grid.free(c)) free.push_back(c);
  std::vector<Agent> team;
  std::vector<CellId> starts;
  for (int i = 0; i < agents; ++i) {
    team.push_back({i, 0.35});
    starts.push_back(free[(std::size_t(i) * 7919) % free.size()]);
  }
  Pipeline pipe = Pipeline::from_string(test_support::pipeline_toml(8, true), "bench.toml", test_support::registry());
  auto source = test_support::registry().create<TaskSource>("random");
  source->configure(Params::from_toml("rate = 100.0\nerrands = 2\n"));
  source->start({&grid, "", team.size(), 0});
  auto assigner = test_support::registry().create<TaskAssigner>("greedy");
  assigner->configure(Params());
  RunnerOptions o;
  o.escape_steps = 10;
  o.replan_early = ReplanEarly::Off;  // a window every 5 steps: steps 100, 105, ... plan
  Runner runner(pipe, grid, *source, *assigner, o);
  FloorEvent fail;
  fail.kind = FloorEvent::Kind::Fail;
  fail.step = 98;
  fail.agent = 0;
  fail.duration = 50;  // down 98..148: the planning grid changes at the windows of steps 100 and 150
  runner.set_events({fail});
  CpuSteps steps;
  RunStats s;
  ASSERT_TRUE(runner.run(team, starts, 300, 0, Deadline::never(), steps, s).ok());
  std::vector<double> window;  // the CPU of each window (the step that plans it)
  for (std::size_t k = 0; k < steps.cpu.size(); k += 5) {
    double sum = 0;
    for (std::size_t j = k; j < k + 5 && j < steps.cpu.size(); ++j) sum += steps.cpu[j];
    window.push_back(sum);
  }
  std::vector<double> sorted = window;
  std::sort(sorted.begin(), sorted.end());
  std::printf("window CPU ms: median %.2f, at the breakdown (step 100) %.2f, at the recovery (step 150) %.2f, "
              "the window after (105) %.2f\n",
              sorted[sorted.size() / 2], window[20], window[30], window[21]);
}

}  // namespace
}  // namespace taut
