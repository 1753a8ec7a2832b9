// The resolver contract suite on delay_resolver, loaded like taut loads it.
#include <taut/testing/resolver_contract.hpp>

TAUT_RESOLVER_CONTRACT_TESTS(DelayResolver, "delay_resolver", "max_delay = 8.0")
