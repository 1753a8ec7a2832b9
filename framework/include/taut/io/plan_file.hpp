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
// "frame" (after "map_hash"), for maps with a world frame (ROS map_server
// maps, OctoMap slices) and for plans written in metres:
//   "frame": {"resolution": metres per cell, "origin": [x, y], "units": "cells" | "m"}
// resolution and origin as in the map's YAML (origin: the outer corner of the
// bottom-left cell). With "units": "m" (version 3) each path's x, y are
// metres in the map frame, x = origin_x + (px + 1/2) * resolution and
// y = origin_y + (height - 1/2 - py) * resolution for plan coordinates
// (px, py); start and goal stay cells. Readers return plan coordinates
// (values within 1e-9 of a cell centre's coordinate read as it).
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

// Where the map sits in the world, and the units of the written paths.
struct PlanFrame {
  bool recorded = false;  // false: no "frame" member (a map without a world frame)
  double resolution = 1.0;
  double origin_x = 0.0, origin_y = 0.0;
  bool metres = false;    // paths written in metres
};

struct PlanFile {
  std::string map;
  int width = 0;
  int height = 0;
  std::string map_hash;                     // empty: not recorded (older files)
  PlanFrame frame;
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
