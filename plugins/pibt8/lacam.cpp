#include "lacam.hpp"

#include <algorithm>
#include <chrono>
#include <string>

#include "splitmix.hpp"

namespace taut::pibt8 {

namespace {
std::uint64_t hash_of(const Configuration& c) {
  std::uint64_t h = 0x84222325CBF29CE4ull;
  for (CellId v : c) h = (h ^ std::uint64_t(std::uint32_t(v))) * 0x100000001B3ull;
  return h ^ (h >> 29);
}
}  // namespace

Lacam::Lacam(Pibt& pibt, const GridMoves& moves, const Priorities& priorities,
             std::vector<CellId> goals, std::uint64_t seed)
    : pibt_(pibt),
      moves_(moves),
      priorities_(priorities),
      goals_(std::move(goals)),
      rng_(seed ^ 0xD1B54A32D192ED03ull),
      buckets_(1u << 12, nullptr) {}

Lacam::HighNode* Lacam::find(const Configuration& c, std::uint64_t h) const {
  for (HighNode* n = buckets_[h & (buckets_.size() - 1)]; n; n = n->same_hash)
    if (n->config == c) return n;
  return nullptr;
}

Lacam::HighNode* Lacam::add(Configuration c, PriorityValues p, HighNode* parent) {
  if (nodes_.size() >= buckets_.size()) {  // keep the load factor below one
    std::vector<HighNode*> bigger(buckets_.size() * 2, nullptr);
    for (HighNode& n : nodes_) {
      HighNode*& b = bigger[hash_of(n.config) & (bigger.size() - 1)];
      n.same_hash = b;
      b = &n;
    }
    buckets_.swap(bigger);
  }
  HighNode& n = nodes_.emplace_back();
  n.config = std::move(c);
  n.priorities = std::move(p);
  n.parent = parent;
  n.depth = parent ? parent->depth + 1 : 0;
  for (std::size_t i = 0; i < goals_.size(); ++i) n.at_goal += n.config[i] == goals_[i];
  enqueue(n, new_low(nullptr, {-1, kNoCell}));  // the unconstrained root
  HighNode*& b = buckets_[hash_of(n.config) & (buckets_.size() - 1)];
  n.same_hash = b;
  b = &n;
  return &n;
}

Lacam::LowNode* Lacam::new_low(const LowNode* parent, Constraint c) {
  LowNode& l = lows_.emplace_back();
  l.parent = parent;
  l.constraint = c;
  l.depth = parent ? parent->depth + 1 : 0;
  return &l;
}

void Lacam::enqueue(HighNode& node, LowNode* low) {
  if (node.tail)
    node.tail->next = low;
  else
    node.head = low;
  node.tail = low;
}

// The children of a low-level node constrain the next agent in priority
// order to each of its cells, in random order.
void Lacam::expand(HighNode& node, const LowNode& low, const std::vector<std::int32_t>& order) {
  const std::size_t depth = std::size_t(low.depth);
  if (depth >= order.size()) return;
  const std::int32_t i = order[depth];
  const CellId u = node.config[i];
  CellId cells[9];
  int count = 0;
  for (std::uint32_t mask = moves_.mask(u); mask != 0; mask &= mask - 1)
    cells[count++] = moves_.target(u, __builtin_ctz(mask));
  for (int k = count - 1; k > 0; --k) std::swap(cells[k], cells[splitmix64(rng_) % (k + 1)]);
  for (int k = 0; k < count; ++k) enqueue(node, new_low(&low, {i, cells[k]}));
}

std::size_t Lacam::bytes() const {
  const std::size_t per_node =
      sizeof(HighNode) + goals_.size() * (sizeof(CellId) + sizeof(float)) + 2 * sizeof(void*);
  return nodes_.size() * per_node + lows_.size() * sizeof(LowNode) +
         buckets_.size() * sizeof(HighNode*) +
         std::size_t(edge_count_) * sizeof(std::pair<HighNode*, std::int64_t>);
}

void Lacam::trace(const HighNode* node, std::vector<Configuration>& out) {
  out.clear();
  for (; node; node = node->parent) out.push_back(node->config);
  std::reverse(out.begin(), out.end());
}

Status Lacam::search(const Configuration& starts, const LacamLimits& limits,
                     const Deadline& deadline, LacamResult& result) {
  const auto t0 = std::chrono::steady_clock::now();
  result = {};
  nodes_.clear();
  lows_.clear();
  edge_count_ = 0;
  std::fill(buckets_.begin(), buckets_.end(), nullptr);
  const bool anytime = limits.anytime;
  HighNode* root = add(starts, priorities_.initial(), nullptr);
  if (anytime) root->h = heuristic(starts);
  std::vector<HighNode*> open{root};
  const HighNode* best = open.back();
  HighNode* goal = nullptr;  // anytime: the goal configuration once found
  const HighNode* ordered = nullptr;  // the node `order` belongs to
  std::vector<std::int32_t> order;
  Configuration next;
  Status status = Status::success();
  result.nodes = 1;
  // Anytime: the goal's g as it was, to count improvements.
  const auto note_improvement = [&](std::int64_t before) {
    if (goal && goal->g < before) ++result.improvements;
  };

  while (!open.empty()) {
    if (deadline.expired()) {
      if (goal) break;  // the best plan so far is the answer
      status = Status::error(
          deadline.cancelled() ? Code::Cancelled : Code::Timeout,
          "deadline passed after " + std::to_string(result.nodes) + " configurations");
      break;
    }
    if (goal && limits.improve_until.expired()) break;
    if (limits.relieve && !limits.relieve()) {
      status = Status::error(Code::OutOfMemory,
                             "the distance tables' working set does not fit in table_cache_mb (after " +
                                 std::to_string(result.nodes) + " configurations)");
      break;
    }
    // LaCAM*'s restarts (lacam3): now and then search on from the starts.
    if (goal && (splitmix64(rng_) & 1023) == 0) open.push_back(root);
    if (limits.max_bytes > 0 && bytes() + open.size() * sizeof(HighNode*) > limits.max_bytes) {
      result.out_of_budget = !goal;
      break;
    }
    HighNode& top = *open.back();
    if (goal && top.g + top.h >= goal->g) {  // cannot improve the best plan
      open.pop_back();
      continue;
    }
    if (top.at_goal == goals_.size()) {
      result.solved = true;
      best = &top;
      if (!anytime) break;
      goal = &top;
      result.first_cost = top.g;
      result.first_solution_ms =
          std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
      measure(goal, result.first_sum_of_costs, result.first_length);
      open.pop_back();
      continue;
    }
    if (top.depth >= limits.max_depth && limits.max_depth > 0) break;
    if (!top.head) {
      open.pop_back();
      ++result.backtracks;
      continue;
    }
    const LowNode& low = *top.head;
    top.head = low.next;
    if (!top.head) top.tail = nullptr;
    if (ordered != &top) {
      Priorities::order(top.priorities, order);
      ordered = &top;
    }
    expand(top, low, order);
    constraints_.resize(std::size_t(low.depth));
    for (const LowNode* l = &low; l->parent; l = l->parent)
      constraints_[l->depth - 1] = l->constraint;
    if (!goal && limits.max_pibt_calls > 0 && result.pibt_calls >= limits.max_pibt_calls) {
      result.out_of_budget = true;
      break;
    }
    ++result.pibt_calls;
    if (!pibt_.next(top.config, order, constraints_, next)) continue;
    const std::uint64_t h = hash_of(next);
    if (HighNode* known = find(next, h)) {  // seen: search on from there
      if (anytime && known != &top) {
        const std::int64_t c = edge_cost(top.config, known->config);
        link(top, *known, c);
        if (top.g + c < known->g) {
          const std::int64_t before = goal ? goal->g : 0;
          rewire(top, goal != nullptr, open, result);
          note_improvement(before);
        }
      }
      if (known != &top) open.push_back(known);
      ++result.revisits;
      continue;
    }
    if (limits.max_nodes > 0 && result.nodes >= limits.max_nodes) {
      result.out_of_budget = !goal;
      break;
    }
    PriorityValues p = top.priorities;
    priorities_.advance(p, next);
    const std::int64_t c = anytime ? edge_cost(top.config, next) : 0;
    HighNode* child = add(next, std::move(p), &top);
    ++result.nodes;
    if (child->at_goal >= best->at_goal && !goal) best = child;
    if (anytime) {
      child->g = top.g + c;
      child->h = heuristic(child->config);
      link(top, *child, c);
      if (goal && child->g + child->h >= goal->g) continue;  // known, never searched
    }
    open.push_back(child);
  }
  if (goal) {
    best = goal;
    result.cost = goal->g;
    result.cost_bound = root->h;
    result.exhausted = open.empty();
    measure(goal, result.sum_of_costs, result.length);
  }
  trace(best, result.path);
  result.bytes = bytes();
  return status;
}

}  // namespace taut::pibt8
