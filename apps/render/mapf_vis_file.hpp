#pragma once
// The plain-text grid plan read by Kei18's mapf-visualizer and the paper's
// reference tools: one line per time step, every agent's cell in agent order,
// each "(x,y)" followed by a comma, x the column and y the row from the
// top-left:
//   0:(5,16),(21,29),
//   1:(5,17),(21,28),
#include <string>
#include <vector>

#include "taut/core/grid.hpp"
#include "taut/core/plan.hpp"

namespace taut::render {

std::string mapf_vis_text(const Grid& grid, const DiscretePlan& plan);
// Atomic write; `path` "-" writes to standard output. Throws Error(InputError)
// when the file (or standard output) cannot be written.
void write_mapf_vis_file(const Grid& grid, const DiscretePlan& plan, const std::string& path);

// paths[i][k] is agent i's cell at step k. Lines without ":(" are skipped
// (headers such as "solution="); throws Error(InputError) with file:line on a
// malformed line or a line whose agent count differs from the first.
std::vector<std::vector<Cell>> read_mapf_vis_file(const std::string& path);

}  // namespace taut::render
