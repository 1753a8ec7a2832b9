#pragma once
// The exact test behind the exact string puller (exact_puller.hpp): is a
// candidate stretch of one agent's trajectory clear of every other agent's
// current trajectory over the stretch's time span? Contact is the framework's
// rule (disks closer than r_i + r_j, continuous time, every common linear
// piece in closed form, as taut::piece_contact); nothing is sampled.
//
// Candidates come from the framework's spatio-temporal TrajectoryIndex, one
// query per index window, so a test touches only the agents whose segments
// come near the part of the stretch in that window, and only over it. The index answers with a superset (stale entries of
// trajectories that changed since stay in it); each candidate is tested
// against its current trajectory. Two shortcuts give the same answers sooner:
// the neighbour that refused the agent's previous candidate is tested first,
// and a neighbour whose positions over the window stay in a box farther than
// R from the stretch's box is skipped.
#include <cstdint>
#include <vector>

#include "taut/core/trajectory_index.hpp"

namespace taut::string_pull {

// True iff a disk moving along `stretch` (waypoints, t strictly increasing)
// stays at least R away (less a tolerance half the framework's) from a disk
// moving along `other` over [from, to] within [stretch.front().t,
// stretch.back().t]; `other` rests at its ends outside its own span.
bool stretch_clear(const std::vector<Waypoint>& stretch, const Trajectory& other, double R,
                   double from = -1e300, double to = 1e300);

class NeighbourCheck {
 public:
  // `trajectories` is the live set: the caller changes an agent's trajectory
  // in place and then calls committed(). It and `radii` must outlive this.
  NeighbourCheck(const Grid& grid, const std::vector<Trajectory>& trajectories,
                 const std::vector<double>& radii, double t0);

  // True iff `agent` moving along `stretch` meets no other agent.
  bool clear(int agent, const std::vector<Waypoint>& stretch);

  // Agent's trajectory changed over [from, to]: enter its new pieces.
  void committed(int agent, double from, double to) {
    index_.insert(agent, from, to);
    ++generation_;
    refresh_boxes(agent, from, to);
  }

  std::int64_t pairs_tested() const { return pairs_tested_; }

 private:
  const std::vector<Trajectory>& trajectories_;
  const std::vector<double>& radii_;
  double max_radius_ = 0.0;
  TrajectoryIndex index_;
  // The index's candidates for one window's query, remembered per window
  // (direct-mapped) until the index changes.
  struct Memo {
    std::uint64_t generation = ~std::uint64_t{0};
    std::int32_t window = -1;
    double from = 0.0, to = 0.0;
    TrajectoryIndex::Buckets box{};
    std::vector<int> agents;
  };
  const std::vector<int>& candidates(std::int32_t window, const TrajectoryIndex::Buckets& box, double from,
                                     double to);
  std::vector<Memo> memo_ = std::vector<Memo>(1024);
  std::uint64_t generation_ = 0;
  std::vector<char> seen_;  // the index's scratch
  // Per agent and index window, the box of its positions over the window
  // (a little more): a cheap first "apart" test. At most kMaxBoxes in all:
  // windows past windows_ go without.
  // Floats rounded outwards: 16 bytes, and never smaller than the exact box.
  struct Box {
    float lo[2], hi[2];
  };
  std::int32_t windows_ = 0;
  std::vector<Box> boxes_;  // [agent * windows_ + window]
  void refresh_boxes(int agent, double from, double to);
  int blocked_ = -1;  // the agent whose candidate blocker_ refused last
  int blocker_ = -1;
  std::int64_t pairs_tested_ = 0;
};

}  // namespace taut::string_pull
