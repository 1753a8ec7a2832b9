#pragma once
// One resolve() call, the repair step ("ApplySIPP") of Chakravarty et al., "A
// Scalable Post-Processing Pipeline for Large-Scale Free-Space Multi-Agent
// Path Planning with PiBT" (Sec. 3.2, Algorithm 1): finds the colliding pairs
// with the framework's validator, keeps the higher-priority agent of each pair and replans the
// other's conflicting stretch with SIPP (rejoining its own trajectory at a
// later anchor at the original time), and falls back to the raw grid moves
// for whatever SIPP cannot fix. Repeats until the validator passes.
//
// Priority: the agent with more remaining path length after the first
// contact keeps its trajectory; ties go to the lower index; a held agent
// (Query::held) always keeps it and is never replanned. When neither
// agent can be replanned, the agent that is off its raw plan at the contact
// (the lower-priority one if both are) goes back to its raw moves for the
// stretch around the contact. Raw stretches are collision-free against each
// other, so every fallback removes smoothing for good and the loop ends.
#include <map>
#include <optional>
#include <queue>
#include <string>
#include <tuple>
#include <vector>

#include "moving_obstacles.hpp"
#include "sipp_planner.hpp"
#include "stretch.hpp"
#include "taut/core/deadline.hpp"
#include "taut/core/plan.hpp"
#include "taut/core/problem.hpp"
#include "taut/core/status.hpp"
#include "taut/core/validator.hpp"
#include "taut/core/trajectory_index.hpp"

namespace taut::sipp {

struct RepairOptions {
  SippOptions sipp;
  double time_budget = 0.5;        // seconds of SIPP per conflict
  double total_time_budget = 10.0; // seconds of SIPP per call
  long long total_expansions = 0;  // SIPP states expanded per call; then raw fallback (0: no limit)
  double rejoin_window = 48.0;     // rejoin candidates within this time after the contact
  int max_rejoins = 12;            // rejoin candidates per search
  int start_anchors = 4;           // start anchors tried, latest first
  bool try_both = true;            // replan the higher-priority agent if the other fails
  int max_pair_attempts = 8;       // SIPP attempts per pair before falling back
  int corridor = 6;                // cells a replan may stray from its own stretch (0: any)
};

struct RepairStats {
  int conflicts_found = 0;      // colliding pairs in the input
  int obstacle_agents = 0;      // agents reverted for hitting the map or malformed
  int resolved_by_sipp = 0;     // conflicts fixed by a SIPP replan
  int reverted = 0;             // conflicts fixed by going back to raw moves
  int conflicts_remaining = 0;  // after the last validation
  int sipp_searches = 0;
  int validations = 0;
  bool deadline_hit = false;   // the run's deadline stopped the repair
  double sipp_search_ms = 0.0;
};

class ConflictRepair {
 public:
  ConflictRepair(const Problem& problem, const DiscretePlan& raw, std::vector<Trajectory>& trajectories,
                 const RepairOptions& options, const Deadline& deadline);
  ~ConflictRepair();

  // Repairs the trajectories in place. Timeout (Cancelled when the flag is
  // raised) once the run's deadline has passed: the trajectories are then
  // left half repaired. Its own budgets (time_budget, total_time_budget,
  // total_expansions) only end the SIPP searches: what is left goes back to
  // raw moves and the result is valid.
  Status run(RepairStats& stats);

 private:
  struct Pending {
    double time;
    int a, b;
    friend bool operator>(const Pending& x, const Pending& y) {
      return std::tie(x.time, x.a, x.b) > std::tie(y.time, y.a, y.b);
    }
  };

  const RawPath& raw(int agent);
  double radius(int agent) const { return radii_[agent]; }
  bool sipp_allowed() const;
  void push(int a, int b, double t);
  void process(RepairStats& stats);
  bool replan(int agent, double contact, const Deadline& budget, RepairStats& stats);
  // Back to raw moves around `contact`; false if the agent already follows them.
  bool revert_stretch(int agent, double contact);
  void revert_whole(int agent);
  // Marks the cells within options_.corridor of the agent's raw cells and
  // input positions over [from step, to step] in corridor_.
  void mark_corridor(int agent, int k0, int k1);
  // Agents whose trajectories may come near `tr` during [from, to].
  std::vector<int> neighbours(int self, const Trajectory& tr, double from, double to) const;
  // Queues the pairs agent `self` collides with during [from, to].
  void queue_conflicts(int self, double from, double to);
  ValidationReport validate_now(RepairStats& stats) const;
  Status repair(RepairStats& stats);
  Status late(const RepairStats& stats) const;  // Timeout or Cancelled

  const Problem& problem_;
  const DiscretePlan& raw_plan_;
  std::vector<Trajectory>& trajs_;
  const RepairOptions& options_;
  SippOptions sipp_;  // options_.sipp with the problem's lanes, fitted to the grid
  const Deadline& deadline_;
  double t0_;
  std::vector<double> radii_;
  std::vector<std::optional<RawPath>> raw_paths_;
  std::optional<TrajectoryIndex> index_;
  std::optional<MovingObstacles> obstacles_;
  std::priority_queue<Pending, std::vector<Pending>, std::greater<>> queue_;
  std::map<std::pair<int, int>, int> attempts_;
  Deadline total_budget_;
  bool allow_sipp_ = true;
  long long expansions_used_ = 0;
  std::vector<char> corridor_;       // one flag per cell
  std::vector<CellId> corridor_set_;  // the flags that are up
  std::string raw_conflict_;  // set when two raw stretches collide
};

}  // namespace taut::sipp
