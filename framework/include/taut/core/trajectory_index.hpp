#pragma once
// Used by the SIPP resolver and the exact string puller.
// A spatial hash over the agents' trajectories in time windows, so that
// "who can come near this box during these times" looks at a few buckets
// instead of every agent. Buckets are B x B cells and windows W time units; a
// piece of a trajectory is entered in every (bucket, window) its bounding box
// touches. Agents also
// rest at their first waypoint before it and at their last forever after: those
// resting places are entered once, without a window.
//
// Storage is dense: one small agent list per (bucket, window), so a query
// reads its buckets' lists directly (the lists' chunks share one pool). Windows after the 2^22 / buckets-th are
// folded into the last one (still a superset).
//
// The index answers with a superset: when a trajectory changes, its new pieces
// are added (insert()) and its old entries stay. Callers test each candidate
// against the agent's current trajectory, so stale entries cost time only.
#include <cstdint>
#include <vector>

#include "taut/core/export.hpp"
#include "taut/core/grid.hpp"
#include "taut/core/trajectory.hpp"

namespace taut {

// One hit: agent `agent` may be near during window `window` (t in
// [t0 + window W, t0 + (window + 1) W]), or resting (window = kBefore / kAfter).
struct IndexHit {
  int agent;
  std::int32_t window;
  static constexpr std::int32_t kBefore = -1;
  static constexpr std::int32_t kAfter = -2;
  friend bool operator<(const IndexHit& x, const IndexHit& y) {
    return x.agent != y.agent ? x.agent < y.agent : x.window < y.window;
  }
  friend bool operator==(const IndexHit&, const IndexHit&) = default;
};

class TAUT_API TrajectoryIndex {
 public:
  TrajectoryIndex(const Grid& grid, const std::vector<Trajectory>& trajectories, double t0,
                  int bucket_cells = 8, double window = 4.0);

  // Adds agent's current trajectory over [from, to] (its new pieces after a
  // change).
  void insert(int agent, double from, double to);

  // Every (agent, window) whose entry lies within `margin` of the box
  // [lo, hi] during [from, to] (to may be +inf), sorted, without duplicates.
  // Resting entries are reported only when the rest overlaps [from, to].
  void query(const Vec2& lo, const Vec2& hi, double margin, double from, double to,
             std::vector<IndexHit>& out) const;

  // The buckets a query of the box [lo, hi] with `margin` reads.
  struct Buckets {
    int x0, y0, x1, y1;
    friend bool operator==(const Buckets&, const Buckets&) = default;
  };
  Buckets buckets(const Vec2& lo, const Vec2& hi, double margin) const;

  // The agents of query()'s hits for the same buckets and times, sorted,
  // without duplicates (the same set, without sorting (agent, window) pairs).
  // `seen` is scratch: at least one entry per agent, all zero, left all zero.
  void query_agents(const Buckets& box, double from, double to, std::vector<int>& out,
                    std::vector<char>& seen) const;

  double t0() const { return t0_; }
  // Time range of one window.
  double window_start(std::int32_t w) const { return t0_ + w * window_; }
  double window_length() const { return window_; }

 private:
  int bx(double x) const;
  int by(double y) const;
  std::int32_t window_of(double t) const;
  // A list's agents live in chunks of a pool (newest chunk first), so lists
  // cost no allocation of their own and a query reads few cache lines.
  struct Chunk {
    static constexpr int kSize = 7;
    int agent[kSize];          // -1: free
    std::uint32_t next = 0;    // the next chunk + 1; 0: none
  };
  // The window's list of bucket b (windows past the cap share the last list):
  // the first chunk + 1, 0 when empty.
  std::uint32_t& cell(int b, std::int32_t w);
  std::uint32_t find_cell(int b, std::int32_t w) const;
  template <class F>
  void for_each_agent(std::uint32_t list, F f) const {
    for (; list != 0; list = chunks_[list - 1].next)
      for (int a : chunks_[list - 1].agent)
        if (a >= 0) f(a);
  }
  void add_piece(int agent, const Waypoint& p, const Waypoint& q);
  void add(std::uint32_t& list, int agent);
  static void add(std::vector<int>& list, int agent);

  const std::vector<Trajectory>& trajectories_;
  double t0_;
  int bucket_;
  double window_;
  int nbx_, nby_;
  std::int32_t max_window_ = 0;   // the last window any trajectory reaches
  std::int32_t window_cap_ = 0;   // windows stored: [0, window_cap_]
  std::vector<std::uint32_t> cells_;  // [window * buckets + bucket]: its list
  std::vector<Chunk> chunks_;
  std::vector<std::vector<int>> rest_before_;  // [bucket]: agents resting there before they start
  std::vector<std::vector<int>> rest_after_;   // [bucket]: after they end
};

}  // namespace taut
