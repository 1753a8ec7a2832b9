#pragma once
// The contract every configuration generator meets, as a GoogleTest suite:
//
//   #include "taut/testing/generator_contract.hpp"
//   TAUT_GENERATOR_CONTRACT_TESTS(Pibt8, "pibt8", "connectivity = 8")
//
// (or TAUT_GENERATOR_CONTRACT_TESTS_WITH(Name, factory)). On queries built
// in code (non-square grids with walls, mixed radii, a corridor with one
// passing bay) it holds a generator to its job:
//   - the plan starts at the starts and, when it says it reached the goals,
//     ends at them; it does reach them on these solvable queries;
//   - every step of every agent is a legal move: stay, or one 8-connected step
//     onto a free cell with no corner cutting (both orthogonal cells free for
//     a diagonal);
//   - every step is disk-safe: the plan as trajectories passes the exact
//     validator for the agents' radii;
//   - a goal walled off from its start is reported (an error status or
//     reached_goals = false), never claimed;
//   - a window plans exactly its horizon (query.horizon > 0: that many
//     steps, no fewer), and a second window from where the first ended
//     continues legally on the same instance;
//   - a window keeps its held agents (query.held) in their start cells at
//     every step and plans the others legally around them;
//   - an expired deadline gives Timeout with a legal prefix, or ok with a
//     finished plan; the plan is the same on two runs.
#include "taut/plugin/configuration_generator.hpp"
#include "taut/testing/cases.hpp"
#include "taut/testing/contract.hpp"

namespace taut::testing {

using GeneratorFactory = Factory<ConfigurationGenerator>;

Violations check_generator_reaches_goals_legally(const GeneratorFactory& make);
Violations check_generator_reports_unreachable_goals(const GeneratorFactory& make);
Violations check_generator_windows(const GeneratorFactory& make);
Violations check_generator_keeps_held_agents(const GeneratorFactory& make);
Violations check_generator_expired_deadline(const GeneratorFactory& make);
Violations check_generator_deterministic(const GeneratorFactory& make);

// What is wrong with `plan` as a plan for `query` on `grid`: its first
// configuration, each agent's moves, disk safety, and (if it says so) its
// arrival at the goals. Empty if nothing.
Violations plan_violations(const std::string& name, const Grid& grid, const Query& query,
                           const DiscretePlan& plan);

// The solvable queries (ResolverCase::raw and input unused).
std::vector<ResolverCase> generator_cases();

// Referenced by the TAUT_*_CONTRACT_TESTS macros so the linker keeps the suite.
bool link_GeneratorContract();

class GeneratorContract : public ::testing::TestWithParam<ContractParam<ConfigurationGenerator>> {};

}  // namespace taut::testing

#define TAUT_GENERATOR_CONTRACT_TESTS_WITH(NAME, FACTORY) \
  TAUT_CONTRACT_INSTANTIATE(GeneratorContract, ::taut::ConfigurationGenerator, NAME, FACTORY)

#define TAUT_GENERATOR_CONTRACT_TESTS(NAME, TYPE, PARAMS_TOML)                                 \
  TAUT_GENERATOR_CONTRACT_TESTS_WITH(                                                          \
      NAME, ::taut::testing::registry_factory<::taut::ConfigurationGenerator>(TYPE, PARAMS_TOML, \
                                                                             TAUT_CONTRACT_PLUGIN_DIR))
