#pragma once
// Events files (`taut run --events FILE`, `taut validate RUN --events FILE`):
// one event a line, `#` starts a comment,
//   STEP block X Y [W H]      cells x..x+W-1, y..y+H-1 close at STEP
//   STEP unblock X Y [W H]    and reopen
//   STEP fail AGENT [DURATION] the agent breaks down (for good, or DURATION steps)
// Steps count from 0; cells are (column, row) from the top-left.
// Delay files (`taut run --delays FILE`): lines `STEP AGENT DURATION`.
// Errors throw taut::Error(InputError) "file:line: message".
#include <string>
#include <vector>

#include "taut/core/floor_event.hpp"
#include "taut/core/grid.hpp"
#include "taut/runtime/delay_source.hpp"

namespace taut {

// Events in file order; rectangles inside `grid`, agents below `agents`.
TAUT_API std::vector<FloorEvent> read_floor_events(const std::string& path, const Grid& grid,
                                                   std::size_t agents);
TAUT_API std::vector<DelayEvent> read_delay_file(const std::string& path, std::size_t agents);

}  // namespace taut
