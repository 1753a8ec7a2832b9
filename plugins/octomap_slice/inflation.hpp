#pragma once
// Inflation of obstacles by a disk: every cell whose centre lies within
// `radius` (in cells) of an occupied cell's centre becomes blocked and known.
// Computed with an exact Euclidean distance transform (inflation.cpp), so any
// radius costs time and memory linear in the cells.
#include <cstddef>
#include <vector>

#include "cell_state.hpp"
#include "taut/core/deadline.hpp"
#include "taut/core/grid.hpp"

namespace taut::octomap_slice {

// Blocks the cells around the occupied ones in `states` (indexed by CellId)
// and clears their unknown flag. Returns how many non-occupied cells it
// blocked (free or unknown ones; each counted once). Throws Error(Timeout or
// Cancelled) once the deadline has passed (checked every 64 rows).
std::size_t inflate_obstacles(Grid& grid, const std::vector<CellState>& states, double radius,
                              const Deadline& deadline = Deadline::never());

}  // namespace taut::octomap_slice
