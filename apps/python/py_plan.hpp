#pragma once
// A plan as the Python side sees it: what the plan file holds, the grid plan
// (empty for a plan read from a file) and the run's status.
#include <memory>

#include "taut/core/grid.hpp"
#include "taut/core/plan.hpp"
#include "taut/core/status.hpp"
#include "taut/io/plan_file.hpp"

namespace taut::python {

struct PyPlan {
  std::shared_ptr<Grid> grid;  // null for a plan read from a file
  PlanFile file;
  DiscretePlan raw;
  Status status;
};

}  // namespace taut::python
