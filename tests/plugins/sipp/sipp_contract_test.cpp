// The resolver contract, for the sipp plugin loaded through the registry:
// once with its defaults, once with a tight search budget and 4-connected
// moves at unit speed.
#include "taut/testing/resolver_contract.hpp"

TAUT_RESOLVER_CONTRACT_TESTS(Sipp, "sipp", "")
TAUT_RESOLVER_CONTRACT_TESTS(SippTight, "sipp",
                             "max_expansions = 50\nconnectivity = 4\ndiagonal_duration = 1.4142135")
