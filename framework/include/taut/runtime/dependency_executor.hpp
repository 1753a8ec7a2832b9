#pragma once
// The Action Dependency Graph of
//   W. Hönig, S. Kiesel, A. Tinka, J. W. Durham, N. Ayanian. "Persistent and
//   Robust Execution of MAPF Schedules in Warehouses", RA-L 2019,
// generalised to disks on any-angle trajectories.
//
// Agent i's unit step a is its committed trajectory over plan time a..a+1
// (smoothed segments included); its sweep is the set of points its disk
// covers over that step. Two sweeps conflict when they come within r_i + r_j
// (segment to segment, exact up to a margin of 1e-9). Rules:
//   (1) i may start step a only once every agent j whose step b < a
//       conflicts with it has finished step b;
//   (2) of two conflicting steps at the same plan time a, i's may go while j
//       has not taken its own (j holds at the start of it, or has not reached
//       it) only if i leads j: i's sweep keeps clear of j's start and j's
//       sweep keeps clear of i's end. A convoy's leader leads its follower,
//       not the other way round, so a held robot stops only those behind it.
//
// Collision-free under any delays, given a valid plan. Each agent is always at
// plan time p_i: sweeping its step p_i, or holding at the start of it (the end
// of step p_i - 1). Take two agents with p_j <= p_i. If p_j == p_i they either
// move together, as planned, or one holds at the start of its sweep while the
// other moves, which (2) allows only when the mover keeps clear of that point.
// If p_j < p_i - 1, i started step p_i - 1 (and, if it moves, p_i) only after
// every conflicting step of j before them was done, so j's step p_j, which
// holds j's position, conflicts with neither. If p_j == p_i - 1, j's step
// p_i - 1 is not done while i's is: either they do not conflict, or i led j
// there, and then j's sweep keeps clear of i's end of step p_i - 1, where i
// holds; i's step p_i does not conflict with j's p_i - 1 by (1). Holding
// agents sit on points of their sweeps, moving agents inside theirs, and each
// agent's sweeps are obstacle-free by the plan's validity.
//
// (3) An agent behind the one furthest ahead in plan time runs its planned
//     waits (steps without motion) at once, under (1) and (2), to catch up:
//     executing a step in no time adds no position to the argument above.
//     The runner plans an agent that lags as waiting where its committed
//     plan ends, so its lag shrinks by a window each window.
//
// Deadlock-free under finite delays: the agents at the smallest plan time
// depend only on finished steps (1), and rule (2) holds them back only for
// agents at that same time, so once their delays are over they all go. Hence
// plan time keeps growing for someone; by induction every committed step is
// executed.
//
// Cost: a spatial hash of the steps not executed yet, one bucket per cell;
// committing a step looks up the buckets its sweep's box covers.
#include <cstdint>
#include <deque>
#include <vector>

#include "taut/runtime/executor.hpp"

namespace taut {

class TAUT_API DependencyExecutor : public Executor {
 public:
  // enforce = false moves every agent that is not held, ignoring the
  // dependencies: unsafe, for tests that show what the dependencies prevent.
  explicit DependencyExecutor(bool enforce = true) : enforce_(enforce) {}

  void start(std::size_t agents) override;
  void commit(const CommittedWindow& window) override;
  void advance(std::int64_t step, const std::vector<std::int64_t>& progress,
               const std::vector<std::uint8_t>& held, std::vector<std::uint8_t>& go) override;

  // Dependencies (1) and couplings (2) recorded so far.
  std::int64_t dependencies() const { return dependencies_; }
  std::int64_t couplings() const { return couplings_; }

 private:
  struct Sweep {
    std::vector<Vec2> points;  // the polyline of the step
    Vec2 lo, hi;               // its bounding box
    bool still = false;        // no motion (a planned wait)
  };
  struct Couple {
    std::int32_t agent;  // its step at the same plan time conflicts
    bool lead;           // this step may go while it holds (rule 2)
  };
  struct Step {
    std::int64_t time = 0;
    Sweep sweep;
    std::vector<std::pair<std::int32_t, std::int64_t>> after;  // (agent, last step of it to wait for)
    std::vector<Couple> with;                                 // agents to move with
  };
  struct Entry {
    std::int32_t agent;
    std::int64_t time;
  };
  void buckets(const Sweep& s, double r, int& x0, int& y0, int& x1, int& y1) const;
  const Step* step_of(std::int32_t agent, std::int64_t time) const;
  // Agents whose step at prog[] may start now, rules (1) and (2).
  void decide(const std::vector<std::int64_t>& prog, const std::vector<std::uint8_t>& open);

  bool enforce_;
  int width_ = 0, height_ = 0;
  std::vector<double> radius_;
  std::vector<std::deque<Step>> steps_;       // per agent, steps not executed (and recently executed)
  std::vector<std::int64_t> done_;            // per agent: plan time of its next step (as last seen)
  std::vector<std::vector<Entry>> grid_;      // bucket per cell: steps whose sweep box touches it
  std::vector<std::uint8_t> ready_, open_;
  std::vector<std::int64_t> prog_;
  std::vector<std::int32_t> work_;
  std::int64_t dependencies_ = 0, couplings_ = 0;
};

}  // namespace taut
