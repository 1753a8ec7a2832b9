#pragma once
// Lifelong operation's unit of work: a task is an ordered list of errands
// (cells). The agent serving it goes to each errand in turn; the task is
// finished when its last errand is reached.
#include <cstdint>
#include <vector>

#include "taut/core/grid.hpp"

namespace taut {

struct Task {
  std::int64_t id = 0;          // unique within a run, in release order
  std::int64_t release_step = 0;  // the step it became known
  std::vector<CellId> errands;  // in visiting order, at least one
};

}  // namespace taut
