#pragma once
// The plain text timed task file (`taut run --tasks FILE`):
//
//   # comments and blank lines are ignored
//   # release_step  errand cells in visiting order, each "column,row"
//   0   3,4  10,2
//   7   5,5
//   13  1,1  2,8  4,4
//
// A task becomes known at its release step (>= 0). Lines may come in any
// order; tasks released at the same step keep their file order. Errors throw
// taut::Error(InputError) with "file:line: message".
#include <string>
#include <vector>

#include "taut/core/grid.hpp"
#include "taut/plugin/task.hpp"

namespace taut {

// Tasks sorted by release step (stable). Every errand is a free cell.
TAUT_API std::vector<Task> read_timed_tasks(const std::string& path, const Grid& grid);

}  // namespace taut
