#pragma once
// Seeded random grids and trajectories for tests: grid walks (one waypoint per
// step), thinned walks (long pieces, like smoothed plans) and free continuous
// motion with arbitrary start times, waits and speeds.
#include <cstdint>
#include <vector>

#include "taut/core/grid.hpp"
#include "taut/core/trajectory.hpp"

namespace taut::test_support {

// A W x H grid with each cell blocked with probability `density`.
Grid random_grid(int width, int height, double density, std::uint64_t seed);

// `agents` walks of `steps` legal 8-connected moves (no corner cutting, waits
// included) from distinct free cells; waypoint k at time start_time + k at
// the cell centre. Agents may collide with each other.
std::vector<Trajectory> random_walks(const Grid& grid, int agents, int steps, std::uint64_t seed,
                                     double start_time = 0.0);

// Keeps the first and last waypoint of each trajectory and every other one
// with probability keep (times unchanged), giving pieces that span many steps.
std::vector<Trajectory> thin_waypoints(const std::vector<Trajectory>& trajectories, double keep,
                                       std::uint64_t seed);

struct MotionOptions {
  int min_waypoints = 1;
  int max_waypoints = 8;
  double t_min = 0.0;  // first waypoint time drawn in [t_min, t_max]
  double t_max = 6.0;
  double max_gap = 2.5;            // piece durations drawn in (0, max_gap]
  double x_lo = 0.0, x_hi = 10.0;  // positions drawn in this box
  double y_lo = 0.0, y_hi = 5.0;
  double wait_probability = 0.2;  // a piece of zero velocity
};

// Free continuous motion: random times (not on the integer grid) and
// positions, so pieces have arbitrary speeds and directions.
std::vector<Trajectory> random_motions(int agents, const MotionOptions& options,
                                       std::uint64_t seed);

// Distance between the agents at time t.
double distance_at(const Trajectory& a, const Trajectory& b, double t);

}  // namespace taut::test_support
