// Every shipped plugin through the contract suite of its kind, loaded from
// the build's plugin folder like a third party's would be. (The sipp resolver
// runs the resolver contract in tests/plugins/sipp/sipp_contract_test.cpp.)
#include "taut/testing/generator_contract.hpp"
#include "taut/testing/graph_source_contract.hpp"
#include "taut/testing/smoother_contract.hpp"

TAUT_GENERATOR_CONTRACT_TESTS(Pibt8, "pibt8", "connectivity = 8")
TAUT_GENERATOR_CONTRACT_TESTS(Pibt4, "pibt8", "connectivity = 4")

TAUT_SMOOTHER_CONTRACT_TESTS(StringPull, "string_pull", "critical_regions = true")
TAUT_SMOOTHER_CONTRACT_TESTS(StringPullNaive, "string_pull", "critical_regions = false")

TAUT_GRAPH_SOURCE_CONTRACT_TESTS(OctomapSlice, "octomap_slice",
                                 "file = \"maps/geb079.bt\"\nz_min = 0.1\nz_max = 1.8\nresolution = 0.16", "")
TAUT_GRAPH_SOURCE_CONTRACT_TESTS(MovingAi, "movingai", "", "maps/random-32-32-20.map")
