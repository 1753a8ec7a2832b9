// The task source and assigner contract suites on this folder's modules,
// loaded like taut loads them. TAUT_EXAMPLE_MAP: a map of the installed taut.
#include <taut/testing/assigner_contract.hpp>
#include <taut/testing/task_source_contract.hpp>

TAUT_TASK_SOURCE_CONTRACT_TESTS(EverySource, "every_source", "every = 3\ntasks = 4", TAUT_EXAMPLE_MAP, 50)
TAUT_ASSIGNER_CONTRACT_TESTS(Nearest, "nearest", "")
