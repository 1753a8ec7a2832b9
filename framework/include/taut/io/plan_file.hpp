#pragma once
// The plan file (JSON, format "taut-plan", version 1):
//   {"format": "taut-plan", "version": 1, "map": ..., "width": W, "height": H,
//    "agents": [{"id", "radius", "start": [x, y], "goal": [x, y],
//                "path": [[t, x, y], ...]}],
//    "stats": {"solved": bool, "makespan", "sum_of_costs", "length",
//              "timings_ms": {<stage>: ms, ..., "total": ms}, ...}}
// Coordinates are plan coordinates (cell centres at integers). Later versions
// add fields and never rename these.
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "taut/core/grid.hpp"
#include "taut/core/plan.hpp"
#include "taut/core/problem.hpp"
#include "taut/io/atomic_write.hpp"  // write_file_atomically, for the writers that include this

namespace taut {

struct PlanFile {
  std::string map;
  int width = 0;
  int height = 0;
  std::vector<Agent> agents;
  std::vector<Cell> starts;
  std::vector<Cell> goals;
  std::vector<Trajectory> trajectories;
  bool solved = false;
  Stats stats;                              // numbers, written under "stats"
  std::map<std::string, double> timings_ms;  // written under "stats.timings_ms"
};

TAUT_API std::string plan_to_json(const PlanFile& plan);
// Writes to a temporary file beside `path`, then renames it into place.
TAUT_API void write_plan_file(const PlanFile& plan, const std::string& path);
// Throws Error(InputError) on malformed input: "file:line:col: ..." for JSON
// syntax, "file: agents[3].path[2]: ..." for content in the wrong shape.
TAUT_API PlanFile read_plan_file(const std::string& path);

}  // namespace taut
