#pragma once
// The contract every smoother meets, as a GoogleTest suite:
//
//   #include "taut/testing/smoother_contract.hpp"
//   TAUT_SMOOTHER_CONTRACT_TESTS(StringPull, "string_pull", "critical_regions = true")
//
// (or TAUT_SMOOTHER_CONTRACT_TESTS_WITH(Name, factory)). On collision-free raw
// plans built in code (non-square grids with walls, mixed radii, a window
// that starts at t > 0) it holds a smoother to its job:
//   - it never lengthens an agent's path;
//   - it never moves a start, a goal or the start time, and keeps every
//     agent's goal arrival time;
//   - every trajectory stays well formed (t strictly increasing), inside the
//     map, clear of walls for its disk, and within the top speed sqrt(2);
//   - an expired deadline (ok or Timeout) still keeps all of the above; the output is the same on two runs; one instance
//     smooths several problems in turn.
// (A smoother may introduce agent-agent conflicts: a resolver repairs them.)
#include "taut/plugin/smoother.hpp"
#include "taut/testing/cases.hpp"
#include "taut/testing/contract.hpp"

namespace taut::testing {

using SmootherFactory = Factory<Smoother>;

Violations check_smoother_never_lengthens(const SmootherFactory& make);
Violations check_smoother_keeps_endpoints_and_arrivals(const SmootherFactory& make);
Violations check_smoother_stays_clear_of_walls(const SmootherFactory& make);
Violations check_smoother_expired_deadline(const SmootherFactory& make);
Violations check_smoother_deterministic(const SmootherFactory& make);

// The raw plans the checks smooth (input: the raw plan as trajectories).
std::vector<ResolverCase> smoother_cases();

// Referenced by the TAUT_*_CONTRACT_TESTS macros so the linker keeps the suite.
bool link_SmootherContract();

class SmootherContract : public ::testing::TestWithParam<ContractParam<Smoother>> {};

}  // namespace taut::testing

#define TAUT_SMOOTHER_CONTRACT_TESTS_WITH(NAME, FACTORY) \
  TAUT_CONTRACT_INSTANTIATE(SmootherContract, ::taut::Smoother, NAME, FACTORY)

#define TAUT_SMOOTHER_CONTRACT_TESTS(NAME, TYPE, PARAMS_TOML)                      \
  TAUT_SMOOTHER_CONTRACT_TESTS_WITH(NAME, ::taut::testing::registry_factory<::taut::Smoother>( \
                                              TYPE, PARAMS_TOML, TAUT_CONTRACT_PLUGIN_DIR))
