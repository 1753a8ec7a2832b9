#pragma once
// Things that happen on the floor during a lifelong run, at a step: a
// rectangle of cells closes or reopens (an aisle closed for restocking, a
// fire door), or a robot breaks down (for good, or for a number of steps).
// The runner applies them (taut/runtime/runner.hpp), `taut run --events FILE`
// reads them (taut/io/floor_events.hpp) and the validator checks an executed
// run against the map they make (taut/core/validator.hpp).
#include <cstdint>

namespace taut {

struct FloorEvent {
  enum class Kind { Block, Unblock, Fail };
  Kind kind = Kind::Block;
  std::int64_t step = 0;  // applies from this step on (time `step`)
  // Block / Unblock: the cells x..x+w-1, y..y+h-1 (column, row).
  int x = 0, y = 0, w = 1, h = 1;
  // Fail: the agent that stops, and for how many steps (-1: for good).
  std::int32_t agent = -1;
  std::int32_t duration = -1;
  int line = 0;  // the events file's line, for messages (0: not from a file)
};

}  // namespace taut
