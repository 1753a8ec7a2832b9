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
//
// Anytime mode, LaCAM* (K. Okumura, "Improving LaCAM for Scalable Eventually
// Optimal Multi-Agent Pathfinding", IJCAI 2023; lacam_star.cpp): every node
// keeps its cost g from the starts and the edges to the successors PIBT gave
// it. After the first solution the search goes on; reaching a known
// configuration adds an edge and, when it is cheaper, re-parents that node
// and propagates the saving to its descendants (Dijkstra-like), the goal
// among them; nodes with g + h >= the best solution's cost are pruned. The
// edge cost is the sum over agents not resting at their goal of the move's
// table cost (orthogonal or wait 29, diagonal 41), h the sum of the agents'
// table distances, so h is admissible and the best plan trades time and
// length. Parents are always real PIBT predecessors, so the returned path
// stays disk-safe. An exhausted search proves the plan optimal for this cost
// over the configurations PIBT can generate.
#include <cstdint>
#include <deque>
#include <functional>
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
  std::int64_t max_pibt_calls = 0;  // stop unsolved after this many PIBT calls (0: no cap)
  // LaCAM*: after the first solution, improve it until `improve_until`, or
  // max_nodes, or max_bytes, or an exhausted search.
  bool anytime = false;
  Deadline improve_until = Deadline::never();
  // Called before each configuration is expanded: keeps the distance tables
  // within their budget; false stops the search with OutOfMemory.
  std::function<bool()> relieve;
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
  // Anytime mode (costs in the tables' units, see above):
  std::int64_t cost = 0;        // of the returned path, when solved
  std::int64_t first_cost = 0;  // of the first solution
  std::int64_t cost_bound = 0;  // h of the starts: no plan costs less
  double first_solution_ms = 0.0;
  std::int64_t improvements = 0;  // times the best cost went down
  std::int64_t rewirings = 0;     // nodes whose parent changed
  bool exhausted = false;         // nothing left to search: optimal
  // Sum over agents of the step of their last arrival, and of the lengths of
  // their moves in cells (diagonal sqrt 2), of the first and the returned plan.
  std::int64_t first_sum_of_costs = 0, sum_of_costs = 0;
  double first_length = 0.0, length = 0.0;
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
    HighNode* parent = nullptr;
    std::int64_t depth = 0;
    std::size_t at_goal = 0;
    LowNode* head = nullptr;  // low-level nodes not yet tried, breadth first
    LowNode* tail = nullptr;
    HighNode* same_hash = nullptr;  // chain of the explored table
    std::int64_t g = 0;             // anytime: cost from the starts via parent
    std::int64_t h = 0;             // anytime: admissible cost to the goals
    std::vector<std::pair<HighNode*, std::int64_t>> edges;  // anytime: successors, costs
  };

  HighNode* find(const Configuration& c, std::uint64_t h) const;
  HighNode* add(Configuration c, PriorityValues p, HighNode* parent);
  // LaCAM* (lacam_star.cpp).
  std::int64_t edge_cost(const Configuration& from, const Configuration& to) const;
  std::int64_t heuristic(const Configuration& c) const;
  void link(HighNode& from, HighNode& to, std::int64_t cost);
  void rewire(HighNode& from, bool reopen, std::vector<HighNode*>& open, LacamResult& result);
  // Sum of costs and length of the path to `goal` (see LacamResult).
  void measure(const HighNode* goal, std::int64_t& sum_of_costs, double& length) const;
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
  std::int64_t edge_count_ = 0;          // anytime: edges held
  std::vector<HighNode*> queue_;         // anytime: rewire's work list
};

}  // namespace taut::pibt8
