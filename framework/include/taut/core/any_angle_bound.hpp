#pragma once
// The any-angle lower bound: the Euclidean shortest path of a point from a
// start cell's centre to a goal cell's centre around the blocked cells.
//
// Shortest paths among polygons bend only at convex corners of the obstacles
// (Lozano-Perez and Wesley, "An algorithm for planning collision-free paths
// among polyhedral obstacles", CACM 1979), so A* runs on the visibility graph
// of the convex corners of the blocked region, keeping only edges tangent to
// the obstacle at both ends. Corner-to-corner edges are found once per corner,
// when A* first expands it, and cached for later queries; the start's and the
// goal's edges are checked lazily, when A* pops them.
//
// The model: blocked cells are closed squares, and so is everything outside
// the map. A path may touch them (run along an edge, touch a corner, pass
// between two blocked cells that meet only at a corner) but never enters the
// interior of their union. Every disk of radius r > 0 whose centre moves from
// start to goal without overlapping a blocked cell follows such a path, so the
// result is a lower bound on the length of every trajectory taut can produce.
// It is exact up to floating point: visibility is decided in integer
// arithmetic.
#include <cstddef>
#include <memory>

#include "taut/core/export.hpp"
#include "taut/core/grid.hpp"
#include "taut/core/problem.hpp"

namespace taut {

class TAUT_API AnyAngleBound {
 public:
  // Copies the grid; the object answers any number of queries on it.
  explicit AnyAngleBound(const Grid& grid);
  ~AnyAngleBound();
  AnyAngleBound(AnyAngleBound&&) noexcept;
  AnyAngleBound& operator=(AnyAngleBound&&) noexcept;

  // Length of the shortest any-angle path between the centres of two free
  // cells; +infinity when no path exists. Throws Error(InputError) for a cell
  // off the map or blocked. Not thread-safe (it fills the edge cache).
  double distance(CellId start, CellId goal);

  // Sum of distance(starts[i], goals[i]) over the query's agents.
  double sum(const Query& query);

  // Number of convex corners (visibility graph nodes).
  std::size_t corners() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// One-shot helpers (build the corner graph for a single use).
TAUT_API double any_angle_distance(const Grid& grid, CellId start, CellId goal);
TAUT_API double any_angle_lower_bound(const Grid& grid, const Query& query);

}  // namespace taut
