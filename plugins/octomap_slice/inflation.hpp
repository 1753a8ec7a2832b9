#pragma once
// Inflation of obstacles by a disk: every cell whose centre lies within
// `radius` (in cells) of an occupied cell's centre becomes blocked and known.
// Stamping only from occupied cells that have a non-occupied 8-neighbour is
// exact: the occupied cell nearest to any other cell always has one (the
// neighbour one step towards that cell is nearer still, so it is not
// occupied).
#include <cstddef>
#include <vector>

#include "cell_state.hpp"
#include "taut/core/grid.hpp"

namespace taut::octomap_slice {

// Blocks the cells around the occupied ones in `states` (indexed by CellId)
// and clears their unknown flag. Returns how many non-occupied cells it
// blocked (free or unknown ones; each counted once).
std::size_t inflate_obstacles(Grid& grid, const std::vector<CellState>& states, double radius);

}  // namespace taut::octomap_slice
