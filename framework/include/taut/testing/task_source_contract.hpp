#pragma once
// The contract every task source meets, as a GoogleTest suite:
//
//   #include "taut/testing/task_source_contract.hpp"
//   TAUT_TASK_SOURCE_CONTRACT_TESTS(MySource, "my_source", "rate = 2.0", "maps/my.map", 50)
//
// MAP_PATH is a MovingAI map the source's tasks fit (its grid and
// TaskSourceContext::map_path), AGENTS the team size. The suite plays the
// runner for 200 steps: start() once, then release(0), release(1), ... one
// call per step, with `finished` and `open` as a run gives them (the team
// serves open tasks oldest first, a few steps per errand). It holds a source
// to what the runner relies on (taut/plugin/task_source.hpp):
//   - it releases at least one task in those 200 steps (else a run idles,
//     and nothing below is checked);
//   - every task has at least one errand;
//   - every errand is a free cell of the map;
//   - release() appends: tasks already in `out` stay, first and unchanged;
//   - a second instance, started with the same context (seed) and called
//     the same way, releases the same tasks at the same steps.
// start() and release() failing, or throwing, is reported with its status.
#include <cstdint>
#include <iosfwd>
#include <string>

#include "taut/plugin/task_source.hpp"
#include "taut/testing/contract.hpp"

namespace taut::testing {

using TaskSourceFactory = Factory<TaskSource>;

// The run the suite plays: the map, the team size and the seed.
struct TaskSourceSetup {
  std::string map_path;
  std::size_t agents = 1;
  std::uint64_t seed = 7;
};

Violations check_task_source_releases(const TaskSourceFactory& make, const TaskSourceSetup& setup);
Violations check_task_source_tasks_have_errands(const TaskSourceFactory& make, const TaskSourceSetup& setup);
Violations check_task_source_errands_are_free_cells(const TaskSourceFactory& make, const TaskSourceSetup& setup);
Violations check_task_source_appends(const TaskSourceFactory& make, const TaskSourceSetup& setup);
Violations check_task_source_deterministic(const TaskSourceFactory& make, const TaskSourceSetup& setup);

struct TaskSourceParam {
  std::string name;
  TaskSourceFactory make;
  TaskSourceSetup setup;
};
void PrintTo(const TaskSourceParam& p, std::ostream* os);

// Referenced by the TAUT_*_CONTRACT_TESTS macros so the linker keeps the suite.
bool link_TaskSourceContract();

class TaskSourceContract : public ::testing::TestWithParam<TaskSourceParam> {};

}  // namespace taut::testing

#define TAUT_TASK_SOURCE_CONTRACT_TESTS_WITH(NAME, FACTORY, MAP_PATH, AGENTS)                          \
  namespace taut_contract_TaskSourceContract_##NAME {                                                  \
  using TaskSourceContract = ::taut::testing::TaskSourceContract;                                      \
  [[maybe_unused]] static const bool linked = ::taut::testing::link_TaskSourceContract();              \
  INSTANTIATE_TEST_SUITE_P(NAME, TaskSourceContract,                                                   \
                           ::testing::Values(::taut::testing::TaskSourceParam{                         \
                               #NAME, ::taut::testing::TaskSourceFactory(FACTORY),                     \
                               ::taut::testing::TaskSourceSetup{MAP_PATH, AGENTS}}),                   \
                           [](const auto& info) { return ::taut::testing::contract_name(info.param.name); }); \
  }

#define TAUT_TASK_SOURCE_CONTRACT_TESTS(NAME, TYPE, PARAMS_TOML, MAP_PATH, AGENTS)              \
  TAUT_TASK_SOURCE_CONTRACT_TESTS_WITH(                                                         \
      NAME, ::taut::testing::registry_factory<::taut::TaskSource>(TYPE, PARAMS_TOML,            \
                                                                 TAUT_CONTRACT_PLUGIN_DIR),     \
      MAP_PATH, AGENTS)
