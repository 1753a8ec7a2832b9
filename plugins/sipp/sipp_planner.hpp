#pragma once
// Safe-interval path planning in continuous time (Phillips and Likhachev,
// "SIPP: Safe Interval Path Planning for Dynamic Environments", ICRA 2011).
//
// A state is (cell, safe interval of that cell) with the earliest arrival
// time; waiting inside a safe interval is implicit. Moves are the grid moves
// (8-connected without corner cutting, or 4-connected); each move's earliest
// collision-free departure comes from the closed-form bad-departure intervals
// of the obstacle pieces near it, and every accepted move is then checked
// again with the exact piece test. Obstacles are the other agents'
// trajectories, as disks.
//
// A query starts at (cell, time) and may end at any of several goals
// (cell, time): be at the cell at exactly that time, having waited there since
// arrival. A goal time of +inf means "arrive and stay forever". Goals come in
// order of preference: once one is found the search goes on for a while for
// the ones before it.
#include <unordered_map>
#include <vector>

#include "moving_obstacles.hpp"
#include "safe_intervals.hpp"
#include "taut/core/deadline.hpp"
#include "taut/core/grid.hpp"
#include "taut/core/lanes.hpp"

namespace taut::sipp {

struct SippOptions {
  int connectivity = 8;
  double diagonal_duration = 1.0;  // 1 (as the grid plan) up to sqrt(2) (unit speed)
  int max_expansions = 4000;
  double max_wait = 64.0;  // longest wait considered before one move
  double margin = 0.0;  // extra clearance kept from other agents
  Lanes lanes;          // one-way corridors (taut/core/lanes.hpp); none by default
};

struct SippGoal {
  CellId cell;
  double time;  // kForever: arrive, then stay forever
};

struct SippQuery {
  int agent;  // the agent being planned (its own trajectory is no obstacle)
  double radius;
  CellId start;
  double start_time;
  std::vector<SippGoal> goals;  // in order of preference
  // Cells the search may use (one flag per cell), or null for all.
  const std::vector<char>* allowed = nullptr;
};

struct SippResult {
  bool found = false;
  int goal = -1;                    // index into SippQuery::goals
  std::vector<Waypoint> waypoints;  // from (start_time, start) to the goal
  int expansions = 0;
};

class SippPlanner {
 public:
  SippPlanner(const Grid& grid, const MovingObstacles& obstacles, SippOptions options);

  SippResult plan(const SippQuery& query, const Deadline& deadline);

  // The safe intervals of a disk of radius r resting at cell c, from `from` on
  // (exposed for tests).
  std::vector<Interval> cell_intervals(int agent, double r, CellId c, double from,
                                       double to = kForever) const;

 private:
  struct Node {
    CellId cell;
    int interval;
    double arrival;
    double departure_from_parent;
    int parent;
  };
  const std::vector<Interval>& intervals_of(CellId c);
  double lower_bound_time(CellId a, CellId b) const;
  // Earliest departure in [lo, hi] outside every bad interval (sorted,
  // merged), or +inf.
  static double earliest_free(const std::vector<Interval>& bad, double lo, double hi);
  // The exact check of one move against the collected pieces.
  bool move_is_safe(const Vec2& a, const Vec2& u, double depart, double d) const;

  const Grid& grid_;
  const MovingObstacles& obstacles_;
  SippOptions options_;
  // Per query.
  const SippQuery* query_ = nullptr;
  double horizon_ = kForever;
  std::unordered_map<CellId, std::vector<Interval>> cache_;
  std::vector<ObstaclePiece> pieces_;               // near the node being expanded
  mutable std::vector<ObstaclePiece> cell_pieces_;  // near one cell (safe intervals)
};

}  // namespace taut::sipp
