#pragma once
// What every picture of a plan draws: the map, the plan read through the
// framework's plan reader, each agent's raw grid path when one is given, and
// the conflicts, taken from the plan's own "conflicts" list when it has one
// (plans written with --keep-invalid) or else found by the framework's
// validator.
#include <optional>
#include <string>
#include <vector>

#include "taut/core/grid.hpp"
#include "taut/io/plan_file.hpp"

namespace taut::render {

// A collision between agents a and b (indices into the plan), or, with b < 0,
// agent a touching a blocked cell or leaving the map.
struct ConflictMark {
  int a = 0;
  int b = -1;
  double time = 0.0;      // first contact
  double deepest = 0.0;   // when the overlap is deepest (== time when unknown)
  double depth = 0.0;     // how far the disks overlap (cells), 0 when unknown
};

struct RenderInput {
  Grid grid;
  PlanFile plan;
  std::vector<std::vector<Cell>> raw;  // raw[i]: agent i's cell per step; empty if none given
  std::vector<ConflictMark> conflicts;
  bool conflicts_from_plan = false;    // true: the plan's list; false: a fresh validation
};

struct RenderSources {
  std::string plan;
  std::string raw;  // optional: a mapf-vis text plan or a taut plan file of the raw grid plan
};

// When the plan's trajectories start and end (both 0 for a plan without any).
struct TimeSpan {
  double start = 0.0, end = 0.0;
};
TimeSpan time_span(const PlanFile& plan);

// A taut-plan JSON file or the compact form `taut run` writes.
PlanFile read_plan_to_draw(const std::string& path);

// `plan` read from sources.plan, on `grid` (named `grid_name` in messages),
// which must be the plan's map (check_plan_map). Throws Error(InputError)
// naming the file on bad or mismatched input.
RenderInput load_render_input(const RenderSources& sources, PlanFile plan, Grid grid,
                              const std::string& grid_name);

// The plan file's "conflicts" (and "obstacle_hits") entries, if it has any:
// objects with "agents": [id, id] (or "agent": id) and "first_contact" or
// "time"; optional "min_time" and "depth". nullopt when the plan has no such
// list. Ids are mapped to agent indices.
std::optional<std::vector<ConflictMark>> conflicts_listed_in(const std::string& plan_path,
                                                             const PlanFile& plan);

// The validator's conflicts and obstacle hits for the plan.
std::vector<ConflictMark> validate_conflicts(const Grid& grid, const PlanFile& plan);

}  // namespace taut::render
