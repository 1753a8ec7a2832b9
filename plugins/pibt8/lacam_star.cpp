// LaCAM*'s costs and re-parenting (K. Okumura, "Improving LaCAM for Scalable
// Eventually Optimal Multi-Agent Pathfinding", IJCAI 2023); see lacam.hpp.
#include <cmath>

#include "distance_table.hpp"
#include "lacam.hpp"

namespace taut::pibt8 {

namespace {
// True iff u -> v changes both x and y (told by coordinates: cell ids alone
// cannot tell on maps one or two cells wide).
bool diagonal(const GridMoves& moves, CellId u, CellId v) {
  return moves.x_of(u) != moves.x_of(v) && moves.y_of(u) != moves.y_of(v);
}
}  // namespace

// Agents resting at their goal cost nothing; any other agent pays its move's
// table cost, a wait as much as an orthogonal step.
std::int64_t Lacam::edge_cost(const Configuration& from, const Configuration& to) const {
  std::int64_t cost = 0;
  for (std::size_t i = 0; i < goals_.size(); ++i) {
    const CellId u = from[i], v = to[i];
    if (u == goals_[i] && v == goals_[i]) continue;
    cost += diagonal(moves_, u, v) ? kDiagonalCost : kOrthogonalCost;
  }
  return cost;
}

std::int64_t Lacam::heuristic(const Configuration& c) const {
  std::int64_t h = 0;
  for (std::size_t i = 0; i < goals_.size(); ++i) h += pibt_.distance_to_goal(int(i), c[i]);
  return h;
}

void Lacam::link(HighNode& from, HighNode& to, std::int64_t cost) {
  for (const auto& e : from.edges)
    if (e.first == &to) return;
  from.edges.emplace_back(&to, cost);
  ++edge_count_;
}

// Propagates a lower g from `from` along the known edges: every node reached
// more cheaply takes the node it was reached from as its parent. Edge costs
// are positive (only the goal configuration can cost nothing to leave, and it
// is never left), so parents never form a cycle. Once a plan is known
// (`reopen`), a re-parented node with constraints still untried goes back on
// `open`: it may have been pruned and with its lower g may now beat the best
// plan, so an empty `open` proves the best plan optimal. (Before, every node
// with untried constraints is still on `open`.)
void Lacam::rewire(HighNode& from, bool reopen, std::vector<HighNode*>& open,
                   LacamResult& result) {
  queue_.assign(1, &from);
  for (std::size_t k = 0; k < queue_.size(); ++k) {
    HighNode& n = *queue_[k];
    for (const auto& [m, c] : n.edges) {
      if (n.g + c >= m->g) continue;
      m->g = n.g + c;
      m->parent = &n;
      m->depth = n.depth + 1;
      ++result.rewirings;
      queue_.push_back(m);
      if (reopen && m->head) open.push_back(m);
    }
  }
}

void Lacam::measure(const HighNode* goal, std::int64_t& sum_of_costs, double& length) const {
  std::vector<std::uint8_t> arrived(goals_.size(), 0);  // seen away from the goal, going back
  sum_of_costs = 0;
  length = 0.0;
  std::int64_t t = 0;  // the step of `goal`
  for (const HighNode* n = goal; n && n->parent; n = n->parent) ++t;
  for (const HighNode* n = goal; n && n->parent; n = n->parent, --t) {
    const Configuration& to = n->config;
    const Configuration& from = n->parent->config;
    for (std::size_t i = 0; i < goals_.size(); ++i) {
      if (!arrived[i] && from[i] != goals_[i]) {
        arrived[i] = 1;
        sum_of_costs += t;
      }
      length += to[i] == from[i] ? 0.0 : diagonal(moves_, from[i], to[i]) ? std::sqrt(2.0) : 1.0;
    }
  }
}

}  // namespace taut::pibt8
