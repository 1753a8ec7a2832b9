#pragma once
// taut validate on a compact plan file (taut run's output for large runs):
// checked window by window with the exact validator.
#include <string>

#include "taut/core/grid.hpp"

namespace taut::cli {

// `grid_name` names the grid in messages.
int validate_compact_command(const std::string& plan, Grid grid, const std::string& grid_name, int show);

}  // namespace taut::cli
