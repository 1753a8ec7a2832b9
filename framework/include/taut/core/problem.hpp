#pragma once
// The query, kept apart from the world (the Grid): which agents, where they
// are now, where they go. A receding-horizon runner asks the same pipeline
// many queries on one grid: starts are the agents' current cells, goals may
// change between windows, and one window plans exactly `horizon` steps.
#include <cstdint>
#include <vector>

#include "taut/core/agent.hpp"
#include "taut/core/grid.hpp"
#include "taut/core/lanes.hpp"

namespace taut {

struct Query {
  std::vector<Agent> agents;
  std::vector<CellId> starts;
  std::vector<CellId> goals;
  std::uint64_t seed = 0;
  // Steps to plan, exactly; 0 means "until every agent is at its goal" (up
  // to the generator's own step cap).
  int horizon = 0;
  // Time of the first configuration (windows after the first start later).
  double start_time = 0.0;
  // Optional (lifelong windows): steps agent i has pursued its current goal
  // so far, so a generator with dynamic priorities (PIBT) carries them over
  // between windows. Empty, or one entry per agent.
  std::vector<std::int32_t> waited;
  // One-way corridors every stage keeps to and the validator checks (none by
  // default). A pipeline fills them, fitted to the grid, from its [pipeline]
  // settings when the query has none.
  Lanes lanes;
  // Optional (lifelong windows): empty, or one entry per agent; 1: agent i
  // stays in its start cell for the whole plan (a robot that is delayed or
  // still executing earlier windows). Every stage keeps it there; the
  // pipeline checks that it does. The others plan around it.
  std::vector<std::uint8_t> held;

  std::size_t size() const { return agents.size(); }
  bool is_held(std::size_t i) const { return i < held.size() && held[i] != 0; }
  bool any_held() const;
  double max_radius() const;
};

// A view of one planning problem: the world and the query.
struct Problem {
  const Grid& grid;
  const Query& query;
};

// Checks a query against a grid: sizes agree, starts and goals on free cells,
// no two starts share a cell, nor two goals unless the query is a window
// (horizon > 0: lifelong goals may coincide), radii in (0, 0.5), `held`
// empty or one entry per agent. Throws
// taut::Error(Code::InputError) naming the first offending agent.
TAUT_API void check_query(const Grid& grid, const Query& query);

}  // namespace taut
