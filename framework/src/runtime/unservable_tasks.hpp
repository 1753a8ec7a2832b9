#pragma once
// Tasks that no agent can finish: some errand lies in a region of the map
// that no agent's start reaches (a sealed pocket), or the errands span two
// regions. Such a task is released and never served; a task source that
// reads its tasks from a file counts them at load and warns once.
#include <cstddef>
#include <string>
#include <vector>

#include "taut/core/grid.hpp"
#include "taut/plugin/task.hpp"

namespace taut {

// How many of `tasks` have no start whose region holds all their errands.
// Regions are connected_components() of the free cells (8-connected moves
// without corner cutting reach what 4-connected ones do). Empty `starts`:
// unknown, 0.
std::size_t count_unservable_tasks(const Grid& grid, const std::vector<CellId>& starts,
                                   const std::vector<Task>& tasks);

// Logs one warning naming `file` when count_unservable_tasks() > 0.
void warn_unservable_tasks(const Grid& grid, const std::vector<CellId>& starts, const std::vector<Task>& tasks,
                           const std::string& file);

}  // namespace taut
