#pragma once
// The plan file (JSON, format "taut-plan", version 1):
//   {"format": "taut-plan", "version": 1, "map": ..., "width": W, "height": H,
//    "map_hash": "fnv1a64:<16 hex digits>",
//    "agents": [{"id", "radius", "start": [x, y], "goal": [x, y],
//                "path": [[t, x, y], ...]}],
//    "stats": {"solved": bool, "makespan", "sum_of_costs", "length",
//              "timings_ms": {<stage>: ms, ..., "total": ms}, ...}}
// Coordinates are plan coordinates (cell centres at integers). Later versions
// add fields and never rename these.
//
// "map" is the map as the planner was given it (a path, as typed); readers
// look for it beside the plan file first, then as given. "map_hash" (absent
// in older files) is map_hash() of the grid the plan was made on, so a
// different map of the same name and size is refused.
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
  std::string map_hash;                     // empty: not recorded (older files)
  std::vector<Agent> agents;
  std::vector<Cell> starts;
  std::vector<Cell> goals;
  std::vector<Trajectory> trajectories;
  bool solved = false;
  Stats stats;                              // numbers, written under "stats"
  std::map<std::string, double> timings_ms;  // written under "stats.timings_ms"
};

// "fnv1a64:" and 16 lower-case hex digits: FNV-1a 64 over the grid's cells
// row by row from the top, one byte per cell (1 blocked, 0 free). The same
// for a MovingAI file and for a grid a pipeline's graph stage built.
TAUT_API std::string map_hash(const Grid& grid);

// Throws Error(InputError) "plan_path: ..." when `grid` is not the map a plan
// recorded: another size, or (when a hash is recorded) other cells.
// `grid_name` names the grid in the message.
TAUT_API void check_plan_map(const std::string& plan_path, int width, int height, const std::string& hash,
                             const Grid& grid, const std::string& grid_name);

TAUT_API std::string plan_to_json(const PlanFile& plan);
// Writes to a temporary file beside `path`, then renames it into place.
TAUT_API void write_plan_file(const PlanFile& plan, const std::string& path);
// Throws Error(InputError) on malformed input: "file:line:col: ..." for JSON
// syntax, "file: agents[3].path[2]: ..." for content in the wrong shape.
TAUT_API PlanFile read_plan_file(const std::string& path);

}  // namespace taut
