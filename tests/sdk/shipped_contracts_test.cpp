// Every shipped plugin through the contract suite of its kind, loaded from
// the build's plugin folder like a third party's would be. (The sipp resolver
// runs the resolver contract in tests/plugins/sipp/sipp_contract_test.cpp.)
#include "taut/testing/generator_contract.hpp"
#include "taut/testing/graph_source_contract.hpp"
#include "taut/testing/smoother_contract.hpp"

TAUT_GENERATOR_CONTRACT_TESTS(Pibt8, "pibt8", "connectivity = 8")
TAUT_GENERATOR_CONTRACT_TESTS(Pibt4, "pibt8", "connectivity = 4")
// The generator of configs/exact_smooth_refined.toml, with fewer refiner groups.
TAUT_GENERATOR_CONTRACT_TESTS(Pibt8Refined, "pibt8",
                              "candidate_order = \"straight\"\nsearch = \"lacam\"\nrefine = true\n"
                              "refine_group = 64\nrefine_iterations = 50\nanytime_seconds = 0.0")

TAUT_SMOOTHER_CONTRACT_TESTS(StringPull, "string_pull", "critical_regions = true")
TAUT_SMOOTHER_CONTRACT_TESTS(StringPullNaive, "string_pull", "critical_regions = false")

TAUT_GRAPH_SOURCE_CONTRACT_TESTS(OctomapSlice, "octomap_slice",
                                 "file = \"maps/geb079.bt\"\nz_min = 0.1\nz_max = 1.8\nresolution = 0.16", "")
TAUT_GRAPH_SOURCE_CONTRACT_TESTS(MovingAi, "movingai", "", "maps/random-32-32-20.map")

// The built-in task sources on the maps their tasks fit (a LoRR task file,
// random streams by rate and by pool, a timed file), and the greedy assigner.
#include "taut/testing/assigner_contract.hpp"
#include "taut/testing/task_source_contract.hpp"

TAUT_TASK_SOURCE_CONTRACT_TESTS(Lorr, "lorr", "file = \"maps/random_32_32_20.tasks\"\nreveal = 1.5",
                                "maps/random-32-32-20.map", 100)
TAUT_TASK_SOURCE_CONTRACT_TESTS(RandomRate, "random", "rate = 2.5\nerrands = 3", "tests/fixtures/run/rooms-14x6.map", 8)
TAUT_TASK_SOURCE_CONTRACT_TESTS(RandomPool, "random", "pool = 20", "maps/warehouse-20-40-10-2-1.map", 30)
TAUT_TASK_SOURCE_CONTRACT_TESTS(TimedFile, "timed_file", "file = \"tests/sdk/rooms.tasks\"",
                                "tests/fixtures/run/rooms-14x6.map", 4)

TAUT_ASSIGNER_CONTRACT_TESTS(Greedy, "greedy", "reassign = true")
TAUT_ASSIGNER_CONTRACT_TESTS(GreedyNoReassign, "greedy", "reassign = false")
