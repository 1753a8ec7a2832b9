#pragma once
// taut validate RUN --events FILE: the executed run against the floor as it
// changed (closed cells, breakdowns), after the usual check.
#include <string>

#include "taut/core/grid.hpp"

namespace taut::cli {

// Returns 0 if the run keeps every event, else prints the violations (at most
// `show`) and returns Code::InvalidPlan. `plan` is a plan JSON or a compact run.
int validate_floor(const std::string& plan, const Grid& grid, const std::string& events_path, double leave_within,
                   int show);

}  // namespace taut::cli
