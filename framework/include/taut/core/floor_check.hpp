#pragma once
// The validator's check of an executed run against the floor as it changed
// (taut/core/floor_event.hpp): after a rectangle closes at step s, until it
// reopens, no agent's disk overlaps one of its cells, except an agent whose
// disk overlapped a cell closing at s at time s: for at most `leave_within`
// steps while it gets out it may cross the cells that close at s (a robot
// in the middle of a closed aisle leaves over the aisle's cells); a broken-down agent stops within `leave_within` steps (it may
// finish the steps it was committed to) and does not move again while it is
// down. Exact in
// continuous time, like the validator: a piece's sub-segment against the
// cell's square, at the agent's radius.
#include <cstdint>
#include <vector>

#include "taut/core/floor_event.hpp"
#include "taut/core/grid.hpp"
#include "taut/core/trajectory.hpp"

namespace taut {

struct FloorViolation {
  enum class Kind { EnteredClosed, StayedInClosed, MovedWhileDown };
  Kind kind = Kind::EnteredClosed;
  int agent = 0;
  double time = 0.0;  // the start of the offending piece (clipped to the event)
  Cell cell;          // the closed cell (EnteredClosed, StayedInClosed)
  int event_line = 0; // the event's line in its file (0: not from a file)
};

struct FloorCheckOptions {
  // Steps an agent caught in a closing cell has to get out, and a broken-down
  // agent to come to a stop.
  double leave_within = 30.0;
  std::size_t max_violations = 0;  // stop after this many (0: all)
};

// Checks a run window by window (a compact run file streams so): windows in
// time order, each covering [t0, t1]; the last one also covers what follows.
class TAUT_API FloorChecker {
 public:
  // `events` in any order; the grid is the map at step 0.
  FloorChecker(const Grid& grid, std::vector<double> radii, const std::vector<FloorEvent>& events,
               FloorCheckOptions options = {});
  ~FloorChecker();
  FloorChecker(const FloorChecker&) = delete;
  FloorChecker& operator=(const FloorChecker&) = delete;
  void check(const std::vector<Trajectory>& window, double t0, double t1, bool last);
  const std::vector<FloorViolation>& violations() const;

 private:
  struct Impl;
  Impl* impl_;
};

// The whole run at once.
TAUT_API std::vector<FloorViolation> check_floor(const Grid& grid, const std::vector<Trajectory>& trajectories,
                                                 const std::vector<double>& radii,
                                                 const std::vector<FloorEvent>& events,
                                                 const FloorCheckOptions& options = {});

}  // namespace taut
