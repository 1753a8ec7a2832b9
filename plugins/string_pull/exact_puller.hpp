#pragma once
// Exact string pulling: shortcutting that keeps a collision-free set of
// trajectories collision-free. It follows the shortcut loop of the string
// puller of Chakravarty et al. ("A Scalable Post-Processing Pipeline for
// Large-Scale Free-Space Multi-Agent Path Planning with PiBT", Algorithm 1),
// with the paper's prohibition near other agents (critical waypoints and
// regions) replaced by the exact test it approximates:
//
// A candidate shortcut of agent i replaces its waypoints a..b by the straight
// segment w[a] -> w[b] (a timing from stretch_timing.hpp; the ends keep their
// positions and times). It is accepted only if the swept disk clears the
// obstacles and, by the exact continuous-time test, meets no other agent's
// *current* trajectory over [t_a, t_b] (neighbour_check.hpp). Starting from a
// collision-free set, every accepted change keeps the set collision-free.
//
// Passes: agents in order (most to gain first, by default), each swept once
// from its start: from waypoint a the farthest end b the search (EndSearch)
// finds accepted is taken, and the sweep continues from b. Then each remaining corner is cut (two points on its pieces, at
// their old times, joined straight) where the exact check passes, so later
// passes pull between points off the grid. Passes repeat while something
// shortens, within the budgets.
// Starts, goals and the arrival time at the goal (the last waypoint) never
// change.
#include <cstdint>
#include <vector>

#include "neighbour_check.hpp"
#include "stretch_timing.hpp"
#include "taut/core/deadline.hpp"
#include "taut/core/grid.hpp"

namespace taut::string_pull {

enum class PassOrder { Gain, Index };
// How a sweep looks for the end of a shortcut from waypoint a: Extend tries
// a + 2, a + 3, ... (a few refusals in a row tolerated); Gallop tries a + 2,
// a + 3, a + 5, a + 9, ... up to the first refusal and bisects back, so a
// long straight run costs O(log) tests instead of O(length).
enum class EndSearch { Gallop, Extend };

struct ExactPullOptions {
  int max_passes = 4;
  std::int64_t max_candidates = 0;  // shortcuts tried in all, 0: no limit (deterministic budget)
  double time_budget = 0.0;         // seconds, 0: none (beside the deadline)
  double min_pass_gain = 1e-4;      // stop when a pass shortens the total by less (relative)
  bool retime = true;               // also try Uniform, Early and Late timings
  double retime_speed = 1.0;        // speed of the Early and Late timings
  EndSearch search = EndSearch::Gallop;
  int lookahead = 3;                // Extend: refusals in a row before a sweep stops extending
  PassOrder order = PassOrder::Gain;
  std::uint64_t seed = 0;           // breaks ties in the order
  bool corner_cuts = true;          // after each sweep, cut the remaining corners where possible
  bool debug_check = false;         // re-validate every change against all agents (brute force)
};

struct ExactPullReport {
  int passes = 0;
  std::int64_t tried = 0;     // shortcuts tested against the neighbours
  std::int64_t accepted = 0;  // shortcuts taken
  std::int64_t pairs_tested = 0;
  bool budget_hit = false;    // a budget (candidates, time, deadline) ended the passes
  bool debug_failed = false;  // the brute-force check found a contact (a bug)
};

// True iff a time of `frozen` (sorted) lies strictly between `from` and `to`
// (by more than 1e-9 on either side).
bool frozen_between(const std::vector<double>& frozen, double from, double to);
// The farthest waypoint b (a + 1 <= b < w.size()) that a shortcut from w[a]
// may end on: none of `frozen` lies inside (w[a].t, w[b].t). By bisection:
// the test grows with b, and the times with the index.
int farthest_end(const std::vector<Waypoint>& w, int a, const std::vector<double>& frozen);

class ExactPuller {
 public:
  // `frozen[i]`: times of agent i's waypoints that must stay (sorted; empty
  // for none). All references must outlive this; `trajectories` is changed in
  // place and must be collision-free on entry.
  ExactPuller(const Grid& grid, std::vector<Trajectory>& trajectories, const std::vector<double>& radii,
              const std::vector<std::vector<double>>& frozen, const ExactPullOptions& options, double t0);

  ExactPullReport run(const Deadline& deadline);

 private:
  // One sweep of agent i; returns the length it saved.
  double sweep(int agent, const Deadline& deadline);
  // The accepted stretch a..b of agent's waypoints w, or empty.
  std::vector<Waypoint> try_shortcut(int agent, const std::vector<Waypoint>& w, int a, int b);
  // Replaces corners w[k] by two points on its pieces (halfway, else a
  // quarter of the way) where the cut passes; returns the length saved.
  double cut_corners(int agent, std::vector<Waypoint>& w);
  bool frozen_inside(int agent, double from, double to) const;
  bool out_of_budget(const Deadline& deadline);
  std::vector<int> pass_order() const;
  bool brute_force_ok(int agent) const;

  const Grid& grid_;
  std::vector<Trajectory>& trajectories_;
  const std::vector<double>& radii_;
  const std::vector<std::vector<double>>& frozen_;
  ExactPullOptions options_;
  NeighbourCheck check_;
  ExactPullReport report_;
  Deadline budget_;
};

}  // namespace taut::string_pull
