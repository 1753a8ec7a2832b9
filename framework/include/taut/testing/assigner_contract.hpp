#pragma once
// The contract every task assigner meets, as a GoogleTest suite:
//
//   #include "taut/testing/assigner_contract.hpp"
//   TAUT_ASSIGNER_CONTRACT_TESTS(MyAssigner, "my_assigner", "reassign = true")
//
// (or TAUT_ASSIGNER_CONTRACT_TESTS_WITH(Name, factory)). The suite plays the
// runner on worlds built in code (non-square grids with walls; one in two
// parts that no path joins, with agents and tasks in both): agents walk
// shortest paths to their errands, tasks arrive (a few at first, then a
// backlog of more tasks than agents, then a trickle), and assign() is called
// whenever tasks arrive or an agent finishes, with the view the runner builds
// (busy agents, tasks held but not started, nearest_agent / nearest_cell by
// true distance). Every call is held to what the runner relies on
// (taut/plugin/task_assigner.hpp):
//   - well formed: one entry per offered task, each -1 or an agent, never a
//     busy agent, never one agent for two tasks (the run stops at the first
//     call that breaks this; the other checks judge the calls before it);
//   - it leaves no task waiting while an idle agent that can reach the
//     task's first errand gets none;
//   - it never gives a task to an agent that cannot reach its first errand;
//   - a second instance, called with the same views, gives the same
//     assignments.
#include <iosfwd>

#include "taut/plugin/task_assigner.hpp"
#include "taut/testing/contract.hpp"

namespace taut::testing {

using AssignerFactory = Factory<TaskAssigner>;

Violations check_assigner_well_formed(const AssignerFactory& make);
Violations check_assigner_leaves_no_agent_idle_beside_a_task(const AssignerFactory& make);
Violations check_assigner_assigns_only_reachable_tasks(const AssignerFactory& make);
Violations check_assigner_deterministic(const AssignerFactory& make);

// Referenced by the TAUT_*_CONTRACT_TESTS macros so the linker keeps the suite.
bool link_AssignerContract();

class AssignerContract : public ::testing::TestWithParam<ContractParam<TaskAssigner>> {};

}  // namespace taut::testing

#define TAUT_ASSIGNER_CONTRACT_TESTS_WITH(NAME, FACTORY) \
  TAUT_CONTRACT_INSTANTIATE(AssignerContract, ::taut::TaskAssigner, NAME, FACTORY)

#define TAUT_ASSIGNER_CONTRACT_TESTS(NAME, TYPE, PARAMS_TOML)                                 \
  TAUT_ASSIGNER_CONTRACT_TESTS_WITH(NAME, ::taut::testing::registry_factory<::taut::TaskAssigner>( \
                                              TYPE, PARAMS_TOML, TAUT_CONTRACT_PLUGIN_DIR))
