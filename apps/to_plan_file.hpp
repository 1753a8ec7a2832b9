#pragma once
// The plan file of one pipeline run (taut plan --out, and the Python
// module's Plan.save): the map it was made on (path and map_hash), the
// query, the trajectories, the stats and the stage timings.
#include <string>

#include "taut/core/grid.hpp"
#include "taut/io/plan_file.hpp"
#include "taut/runtime/pipeline.hpp"

namespace taut::cli {

// `map` is the --map path as given (empty under a graph stage: the grid's
// name is recorded). The grid's world frame is recorded when it has one (a
// resolution other than 1 or an origin other than (0, 0)); `metres`: the
// paths are written in metres in that frame (taut plan --units m).
PlanFile to_plan_file(const Grid& grid, const std::string& map, const Query& q, const PipelineResult& r,
                      bool metres = false);
// The grid's world frame as a plan records it.
PlanFrame plan_frame(const Grid& grid, bool metres);

}  // namespace taut::cli
