// MovingAI scenarios (framework/src/io/movingai.cpp).
#include <string>

#include "fuzz_target.hpp"
#include "taut/io/movingai.hpp"

TAUT_FUZZ_TARGET(scenario) {
  const taut::Scenario scen = taut::parse_scenario(std::string(data), "fuzz.scen");
  for (const auto& e : scen.entries)
    if (e.line < 2) __builtin_trap();  // entries come after the version line
}
