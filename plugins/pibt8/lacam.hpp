#pragma once
// LaCAM on top of the disk-safe PIBT:
//   K. Okumura. "LaCAM: Search-Based Algorithm for Quick Multi-Agent
//   Pathfinding." AAAI 2023.
//
// A depth-first search over configurations. Each high-level node holds a
// configuration and a lazily grown tree of low-level constraints ("agent a
// goes to cell v next", one agent more per level, in priority order). Each
// visit pops one constraint set and asks PIBT for a successor that meets it;
// a successor seen before is not added again but goes back on top of the
// stack, so the search tries its other constraints next. With no repeated
// configuration the first branch is exactly PIBT's run; when PIBT would
// livelock (two agents swapping in a corridor, say) the constraints push the
// search onto other branches. Every transition is a PIBT step, so every configuration
// pair is disk-safe.
#include <cstdint>
#include <deque>
#include <vector>

#include "pibt.hpp"
#include "priorities.hpp"
#include "taut/core/deadline.hpp"
#include "taut/core/status.hpp"

namespace taut::pibt8 {

struct LacamLimits {
  std::int64_t max_depth = 0;  // stop when the current path has this many steps
  std::int64_t max_nodes = 0;  // stop after this many configurations (0: no cap)
  std::size_t max_bytes = 0;   // stop when the search holds this much (0: no cap)
};

struct LacamResult {
  std::vector<Configuration> path;  // from the starts; ends at the goals if solved
  bool solved = false;
  std::int64_t nodes = 0;       // configurations generated
  std::int64_t backtracks = 0;  // high-level nodes abandoned
  std::int64_t revisits = 0;    // successors that were known configurations
  std::size_t bytes = 0;        // memory held by the search at the end
  bool out_of_budget = false;   // stopped by max_nodes or max_bytes
  std::int64_t pibt_calls = 0;
};

class Lacam {
 public:
  Lacam(Pibt& pibt, const GridMoves& moves, const Priorities& priorities, std::vector<CellId> goals,
        std::uint64_t seed);

  // Searches from `starts`. Unsolved (a limit, a deadline: Timeout or
  // Cancelled), the path leads to the latest configuration with the most
  // agents at their goals.
  Status search(const Configuration& starts, const LacamLimits& limits, const Deadline& deadline,
                LacamResult& result);

 private:
  // A constraint set is a chain: this node's constraint plus its parent's.
  struct LowNode {
    const LowNode* parent = nullptr;
    Constraint constraint{-1, kNoCell};
    std::int32_t depth = 0;
    LowNode* next = nullptr;  // FIFO of the high-level node's tree
  };
  struct HighNode {
    Configuration config;
    PriorityValues priorities;
    const HighNode* parent = nullptr;
    std::int64_t depth = 0;
    std::size_t at_goal = 0;
    LowNode* head = nullptr;  // low-level nodes not yet tried, breadth first
    LowNode* tail = nullptr;
    HighNode* same_hash = nullptr;  // chain of the explored table
  };

  HighNode* find(const Configuration& c, std::uint64_t h) const;
  HighNode* add(Configuration c, PriorityValues p, const HighNode* parent);
  LowNode* new_low(const LowNode* parent, Constraint c);
  static void enqueue(HighNode& node, LowNode* low);
  void expand(HighNode& node, const LowNode& low, const std::vector<std::int32_t>& order);
  std::size_t bytes() const;
  static void trace(const HighNode* node, std::vector<Configuration>& out);

  Pibt& pibt_;
  const GridMoves& moves_;
  const Priorities& priorities_;
  std::vector<CellId> goals_;
  std::uint64_t rng_;
  std::deque<HighNode> nodes_;
  std::deque<LowNode> lows_;
  std::vector<Constraint> constraints_;  // of the low-level node being tried
  std::vector<HighNode*> buckets_;       // explored configurations, open hashing
};

}  // namespace taut::pibt8
