#pragma once
// The contract every conflict resolver meets, as a GoogleTest suite any
// resolver (ours or a third party's) instantiates with one line:
//
//   #include "taut/testing/resolver_contract.hpp"
//   TAUT_RESOLVER_CONTRACT_TESTS(Sipp, "sipp", "time_budget = 0.5")
//
// loads the plugin of that type through taut::Registry (TAUT_PLUGIN_DIR when
// the test defines it, then the registry's usual search path) and configures
// it from the TOML text. TAUT_RESOLVER_CONTRACT_TESTS_WITH(Name, factory)
// takes any callable returning std::shared_ptr<taut::ConflictResolver>
// instead. Link the test with taut::testing.
//
// The cases build small problems in code: grids (non-square, some with
// walls), raw DiscretePlans that are collision-free for disks, and smoothed
// trajectories that collide. They check that the output passes the
// validator, keeps every start and goal and the speed limit, honours an
// expired deadline and a raised cancel flag promptly with a valid plan, is
// the same on two runs, leaves a conflict-free input unchanged, and that one
// instance can resolve several problems in turn.
#include <cstdint>
#include <functional>
#include <iosfwd>
#include <memory>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "taut/core/plan.hpp"
#include "taut/core/problem.hpp"
#include "taut/plugin/conflict_resolver.hpp"

namespace taut::testing {

using ResolverFactory = std::function<std::shared_ptr<ConflictResolver>()>;

struct ResolverContractParam {
  std::string name;
  ResolverFactory make;
};
void PrintTo(const ResolverContractParam& p, std::ostream* os);

// A factory that creates `type` through a Registry that scans `plugin_dir`
// (if not empty) and the default search path, then configures it from
// `params_toml` (the keys of its pipeline table). Unknown keys fail the test.
ResolverFactory registry_resolver(std::string type, std::string params_toml,
                                  std::string plugin_dir = "");

// One resolver problem: a world, a query, its collision-free raw plan and the
// (colliding) trajectories handed to the resolver.
struct ResolverCase {
  std::string name;
  Grid grid;
  Query query;
  DiscretePlan raw;
  std::vector<Trajectory> input;
  Problem problem() const { return {grid, query}; }
};

// A plan from one cell path per agent (shorter paths wait at their last cell).
DiscretePlan plan_from_paths(const Grid& grid, const std::vector<std::vector<Cell>>& paths);
// The query of a plan: starts and goals from its first and last
// configurations, radii cycling through `radii`.
Query query_for_plan(const DiscretePlan& plan, std::vector<double> radii = {0.35},
                     double start_time = 0.0);
std::vector<double> radii_of(const Query& query);

// Two agents whose straightened paths cross diagonally at nearly the same time
// (9 x 6 grid).
ResolverCase diagonal_crossing_case();
// Two agents meeting head-on in a corridor with one passing bay (7 x 3 grid).
ResolverCase head_on_case();
// `agents` agents on a seeded random W x H grid with obstacles: a greedy,
// disk-safe raw plan and a naive string pull of it (straight chords wherever
// the swept disk clears the walls, blind to the other agents). Radii cycle
// through `radii`. The first seed from `seed` on whose input collides is used.
ResolverCase random_case(int width, int height, int agents, std::uint64_t seed,
                         std::vector<double> radii = {0.35}, double start_time = 0.0);

// A raw plan for `query` that is collision-free for the agents' disks by
// construction: each step agents move in turn towards their goals, and a move
// is taken only if its swept disk clears, by the exact test, the moves already
// fixed this step and every agent not yet moved standing still. Agents that
// cannot reach their goals stop where they are; the query's goals are set to
// the final cells.
DiscretePlan greedy_raw_plan(const Grid& grid, Query& query, int max_steps = 200);

// Each agent's raw path pulled into straight chords that clear the walls for
// its disk (times of kept cells unchanged).
std::vector<Trajectory> naive_pull(const Grid& grid, const Query& query, const DiscretePlan& raw);

class ResolverContract : public ::testing::TestWithParam<ResolverContractParam> {
 protected:
  std::shared_ptr<ConflictResolver> make() const;
};

std::string contract_test_name(const ::testing::TestParamInfo<ResolverContractParam>& info);

}  // namespace taut::testing

#ifdef TAUT_PLUGIN_DIR
#define TAUT_RESOLVER_CONTRACT_PLUGIN_DIR TAUT_PLUGIN_DIR
#else
#define TAUT_RESOLVER_CONTRACT_PLUGIN_DIR ""
#endif

// GoogleTest pastes the suite name into identifiers, so it is brought in
// unqualified, inside a namespace of its own per instantiation.
#define TAUT_RESOLVER_CONTRACT_TESTS_WITH(NAME, FACTORY)                                 \
  namespace taut_resolver_contract_##NAME {                                              \
  using ResolverContract = ::taut::testing::ResolverContract;                            \
  INSTANTIATE_TEST_SUITE_P(NAME, ResolverContract,                                       \
                           ::testing::Values(::taut::testing::ResolverContractParam{     \
                               #NAME, ::taut::testing::ResolverFactory(FACTORY)}),       \
                           ::taut::testing::contract_test_name);                         \
  }

#define TAUT_RESOLVER_CONTRACT_TESTS(NAME, TYPE, PARAMS_TOML)                           \
  TAUT_RESOLVER_CONTRACT_TESTS_WITH(                                                    \
      NAME, ::taut::testing::registry_resolver(TYPE, PARAMS_TOML,                       \
                                               TAUT_RESOLVER_CONTRACT_PLUGIN_DIR))
