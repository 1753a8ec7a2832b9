#pragma once
// The one validator every part of taut uses: exact continuous-time disk-disk
// tests between agents, and disk-obstacle clearance against blocked cells and
// the map border. Candidate pairs come from a spatial hash over unit time
// windows, so the work grows with the pairs that come close, not with the
// square of the fleet.
#include <cstddef>
#include <optional>
#include <vector>

#include "taut/core/deadline.hpp"
#include "taut/core/grid.hpp"
#include "taut/core/lanes.hpp"
#include "taut/core/trajectory.hpp"

namespace taut {

struct PairConflict {
  int a = 0;  // agent indices, a < b
  int b = 0;
  double first_contact = 0.0;  // earliest time the disks overlap
  double min_clearance = 0.0;  // min over time of distance - (r_a + r_b); < 0
  double min_time = 0.0;       // when that minimum is reached
};

struct ObstacleViolation {
  int agent = 0;
  double time = 0.0;       // start time of the first offending piece
  double clearance = 0.0;  // distance to the nearest blocked cell or border, minus r
  Cell cell;               // the blocked cell hit, or (-1, -1) for the border
};

// A piece that runs along a one-wide corridor against its lane
// (taut/core/lanes.hpp): along a row (|dy| < 0.5 over the piece) westbound in
// an eastbound row, or the like for columns.
struct LaneViolation {
  int agent = 0;
  double time = 0.0;  // start time of the piece
  Cell cell;          // the corridor cell it runs through
};

struct ValidationReport {
  std::vector<PairConflict> conflicts;         // sorted by first contact
  std::vector<ObstacleViolation> obstacles;    // sorted by time
  std::vector<int> malformed;                  // agents with empty or non-increasing t
  std::vector<LaneViolation> lanes;            // sorted by time; only with options.lanes
  double min_pair_clearance = 0.0;             // smallest distance - (r_a + r_b) seen among
                                               // candidate pairs (+inf if none were close)
  bool ok() const {
    return conflicts.empty() && obstacles.empty() && malformed.empty() && lanes.empty();
  }
};

struct ValidatorOptions {
  bool check_obstacles = true;
  bool check_pairs = true;
  // Stop after this many pair conflicts (0 = all).
  std::size_t max_conflicts = 0;
  // One-way corridors the moves must keep to (none by default); kAlternate
  // lanes are numbered for the grid here unless already fitted.
  Lanes lanes;
  // The run's deadline: once it has passed (or its cancel flag is raised)
  // validate() stops and throws; it never returns a partial report.
  Deadline deadline;
};

// radii[i] is agent i's radius; trajectories[i] its motion. Throws
// Error(InputError) for mismatched radii, and Error(Timeout), or
// Error(Cancelled) when the flag is raised, once options.deadline has passed.
TAUT_API ValidationReport validate(const Grid& grid, const std::vector<Trajectory>& trajectories,
                                   const std::vector<double>& radii,
                                   const ValidatorOptions& options = {});

// The exact test for one pair over all time (no hashing): the reference the
// validator's tests compare against.
TAUT_API std::optional<PairConflict> check_pair(const Trajectory& a, const Trajectory& b,
                                                double ra, double rb);

}  // namespace taut
