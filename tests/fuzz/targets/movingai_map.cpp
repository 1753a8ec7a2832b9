// MovingAI maps (framework/src/io/movingai.cpp).
#include <string>

#include "fuzz_target.hpp"
#include "taut/io/movingai.hpp"

TAUT_FUZZ_TARGET(movingai_map) {
  const taut::Grid grid = taut::parse_movingai_map(std::string(data), "fuzz.map");
  // A map that reads has the size its header declared and a name.
  if (grid.size() != static_cast<std::size_t>(grid.width()) * grid.height() || grid.name != "fuzz.map")
    __builtin_trap();
}
