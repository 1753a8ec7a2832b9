#pragma once
// Building queries: from the first N entries of a MovingAI scenario, or at
// random (seeded) with N distinct starts and N distinct goals in the largest
// connected component of the grid. Both throw taut::Error(InputError) on
// anything a planner cannot use: entries off the map or on obstacles,
// scenario/map size mismatch, duplicate starts or goals, goals unreachable
// from their starts, more agents than the scenario or component holds.
#include <cstdint>

#include "taut/core/problem.hpp"
#include "taut/io/movingai.hpp"

namespace taut {

TAUT_API Query query_from_scenario(const Grid& grid, const Scenario& scenario, int agents,
                                   double radius);
TAUT_API Query random_query(const Grid& grid, int agents, double radius, std::uint64_t seed,
                            int connectivity = 8);

// Component label per cell (-1 for blocked), 8-connected without corner
// cutting or 4-connected.
TAUT_API std::vector<int> connected_components(const Grid& grid, int connectivity = 8);
// The cells of the largest connected component, ascending (of two as large,
// the one holding the lower cell); empty when no cell is free. Where random
// agents and tasks are drawn from.
TAUT_API std::vector<CellId> largest_component(const Grid& grid, int connectivity = 8);

}  // namespace taut
