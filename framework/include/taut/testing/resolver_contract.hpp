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
// instead. Link the test with taut::testing (and GTest::gtest_main).
//
// What it holds a resolver to, on problems built in code (cases.hpp):
//   - every colliding input comes back passing the validator, with status ok;
//   - every start, goal and start time is kept, and the speed limit (sqrt 2);
//   - an agent in no conflict in the input comes back exactly as it came;
//   - a conflict-free input comes back unchanged;
//   - most of what smoothing gained is kept: over the cases where a local
//     repair exists, (raw - repaired) >= kMinGainKept * (raw - smoothed) in
//     total length; reverting every agent to its raw plan keeps nothing;
//   - an expired deadline or a raised cancel flag gives Timeout (or
//     Cancelled), whose output the pipeline discards, or ok with a valid
//     plan; the output is the same on two runs; one instance resolves
//     several problems in turn.
#include <memory>
#include <string>

#include "taut/plugin/conflict_resolver.hpp"
#include "taut/testing/cases.hpp"
#include "taut/testing/contract.hpp"

namespace taut::testing {

using ResolverFactory = Factory<ConflictResolver>;

// The share of the smoothing gain a resolver keeps on the gain cases.
inline constexpr double kMinGainKept = 0.6;

inline ResolverFactory registry_resolver(std::string type, std::string params_toml,
                                         std::string plugin_dir = "") {
  return registry_factory<ConflictResolver>(std::move(type), std::move(params_toml), std::move(plugin_dir));
}

// The checks, each returning what the resolver did wrong (empty: passed).
Violations check_resolver_repairs(const ResolverFactory& make);
Violations check_resolver_speed_limit(const ResolverFactory& make);
Violations check_resolver_keeps_agents_in_no_conflict(const ResolverFactory& make);
Violations check_resolver_keeps_conflict_free_input(const ResolverFactory& make);
Violations check_resolver_keeps_smoothing_gain(const ResolverFactory& make);
Violations check_resolver_expired_deadline(const ResolverFactory& make);
Violations check_resolver_cancel_flag(const ResolverFactory& make);
Violations check_resolver_deterministic(const ResolverFactory& make);
Violations check_resolver_reusable(const ResolverFactory& make);

// The colliding problems every resolver must repair.
std::vector<ResolverCase> colliding_cases();
// The colliding problems where a local repair keeps the smoothing gain.
std::vector<ResolverCase> gain_cases();

// Referenced by the TAUT_*_CONTRACT_TESTS macros so the linker keeps the suite.
bool link_ResolverContract();

class ResolverContract : public ::testing::TestWithParam<ContractParam<ConflictResolver>> {};

}  // namespace taut::testing

#define TAUT_RESOLVER_CONTRACT_TESTS_WITH(NAME, FACTORY) \
  TAUT_CONTRACT_INSTANTIATE(ResolverContract, ::taut::ConflictResolver, NAME, FACTORY)

#define TAUT_RESOLVER_CONTRACT_TESTS(NAME, TYPE, PARAMS_TOML) \
  TAUT_RESOLVER_CONTRACT_TESTS_WITH(                          \
      NAME, ::taut::testing::registry_resolver(TYPE, PARAMS_TOML, TAUT_CONTRACT_PLUGIN_DIR))
