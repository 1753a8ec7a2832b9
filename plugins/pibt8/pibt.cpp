#include "pibt.hpp"

#include <algorithm>
#include <cmath>

#include "splitmix.hpp"

namespace taut::pibt8 {

Pibt::Pibt(const GridMoves& moves, const MoveTable& collisions, std::vector<CellId> goals,
           std::vector<const DistanceTable*> tables, std::uint64_t seed, PibtOptions options)
    : moves_(moves),
      collisions_(collisions),
      options_(options),
      width_(moves.width()),
      goal_(std::move(goals)),
      rng_(seed) {
  const std::size_t n = goal_.size();
  next_.assign(n, kNoCell);
  next_move_.assign(n, 0);
  failed_.assign(n, 0);
  tables_ = std::move(tables);
  neighbours_.resize(n * kMaxNeighbours);
  neighbour_count_.assign(n, 0);
  ghosts_.assign(n, kNoCell);
  occupancy_ = HugeBuffer(2 * moves.size() * sizeof(std::int32_t));
  occupied_now_ = occupancy_.at<std::int32_t>(0);
  occupied_next_ = occupied_now_ + moves.size();
  std::fill(occupied_now_, occupied_now_ + 2 * moves.size(), -1);
}

void Pibt::set_table(int i, const DistanceTable* t) { tables_[i] = t; }

bool Pibt::next(const Configuration& from, std::span<const std::int32_t> order,
                std::span<const Constraint> constraints, Configuration& to) {
  const std::size_t n = goal_.size();
  cur_ = from.data();
  for (std::size_t i = 0; i < n; ++i) occupied_now_[cur_[i]] = std::int32_t(i);
  bool ok = true;
  for (const Constraint& c : constraints)
    if (!(ok = constrain(c.agent, c.cell))) break;
  for (std::size_t k = 0; ok && k < n; ++k) {
    const int i = order[k];
    if (next_[i] == kNoCell) ok = plan(i, -1);
  }
  if (ok) to.assign(next_.begin(), next_.end());
  reset(n);
  return ok;
}

void Pibt::reset(std::size_t n) {
  for (std::size_t i = 0; i < n; ++i) {
    occupied_now_[cur_[i]] = -1;
    if (next_[i] != kNoCell) occupied_next_[next_[i]] = -1;
    next_[i] = kNoCell;
    failed_[i] = 0;
  }
  for (int g = 0; g < ghost_count_; ++g) occupied_next_[ghosts_[g]] = -1;
  ghost_count_ = 0;
}

bool Pibt::constrain(int i, CellId v) {
  const CellId u = cur_[i];
  if (next_[i] != kNoCell || occupied_next_[v] != -1) return false;
  const int dx = moves_.x_of(v) - moves_.x_of(u), dy = moves_.y_of(v) - moves_.y_of(u);
  if (dx < -1 || dx > 1 || dy < -1 || dy > 1) return false;
  const int m = move_index(dx, dy);
  if (!((moves_.mask(u) >> m) & 1u)) return false;
  const std::int32_t k = occupied_now_[v];
  if (k >= 0 && k != i && next_[k] == u) return false;  // swap
  if (options_.disk_rule) {
    gather_neighbours(i);
    // The agent at v must leave; it is planned later and checked against us.
    if (!disk_safe(i, m, k != i && k >= 0 && next_[k] == kNoCell ? k : -1, -1)) return false;
  }
  next_[i] = v;
  next_move_[i] = std::uint8_t(m);
  occupied_next_[v] = i;
  return true;
}

void Pibt::gather_neighbours(int i) {
  const CellId u = cur_[i];
  const int x = moves_.x_of(u), y = moves_.y_of(u);
  const int x0 = std::max(x - 2, 0), x1 = std::min(x + 2, moves_.width() - 1);
  const int y0 = std::max(y - 2, 0), y1 = std::min(y + 2, moves_.height() - 1);
  Neighbour* out = &neighbours_[std::size_t(i) * kMaxNeighbours];
  int count = 0;
  for (int yy = y0; yy <= y1; ++yy) {
    const std::int32_t* row = &occupied_now_[std::size_t(yy) * width_];
    for (int xx = x0; xx <= x1; ++xx) {
      const std::int32_t j = row[xx];
      if (j < 0 || j == i) continue;
      out[count++] = {j, MoveTable::offset_index(xx - x, yy - y)};
    }
  }
  neighbour_count_[i] = std::uint8_t(count);
}

bool Pibt::disk_safe(int i, int move, int pushed, int staying) const {
  const Neighbour* nb = &neighbours_[std::size_t(i) * kMaxNeighbours];
  for (int k = 0, c = neighbour_count_[i]; k < c; ++k) {
    const std::uint32_t bits = collisions_.conflicts(nb[k].offset, move);
    if (bits == 0) continue;
    const int j = nb[k].agent;
    int mj = kStay;
    if (j == staying)
      mj = kStay;
    else if (next_[j] != kNoCell)
      mj = next_move_[j];
    else if (j == pushed)
      continue;  // it will move away; its move is checked against ours
    if ((bits >> mj) & 1u) return false;
  }
  return true;
}

std::uint64_t Pibt::straight_key(int m, std::uint32_t d, std::uint32_t du, const GoalOffset& g,
                                 std::uint64_t r) {
  // A move closer to the goal: its extra length over the shortest way
  // (below the diagonal's cost, as the table is exact), then the Euclidean
  // detour in 1/4096 cells. Any other candidate after them, in PIBT's order.
  if (d < du) {
    const std::uint64_t extra = (is_diagonal(m) ? kDiagonalCost : kOrthogonalCost) + d - du;
    const double mx = kMoves[m].dx, my = kMoves[m].dy;
    const double detour = std::hypot(mx, my) + std::hypot(g.x - mx, g.y - my) - g.norm;
    const auto q = static_cast<std::uint64_t>(std::clamp(detour, 0.0, 3.9) * 4096.0);
    return (extra << 20) | (q << 4) | std::uint64_t(m);
  }
  const std::uint64_t behind = std::uint64_t(d - du) + 64;  // d may be kUnreachable
  return (behind << 20) | ((r & 0x7F) << 4) | std::uint64_t(m);
}

bool Pibt::plan(int i, int waiter) {
  const CellId u = cur_[i];
  const bool pushed = occupied_next_[u] != -1;  // someone takes u: i must leave
  if (options_.disk_rule) gather_neighbours(i);

  // Candidates sorted by (distance to goal, random tie-break, move index).
  std::uint64_t keys[9];
  int count = 0;
  std::uint64_t r = splitmix64(rng_);
  const bool straight = options_.straight && !guidance_;
  const std::uint32_t du = straight ? distance(i, u) : 0;
  GoalOffset goal{};
  if (straight) {
    goal.x = moves_.x_of(goal_[i]) - moves_.x_of(u);
    goal.y = moves_.y_of(goal_[i]) - moves_.y_of(u);
    goal.norm = std::hypot(goal.x, goal.y);
  }
  for (std::uint32_t mask = moves_.mask(u); mask != 0; mask &= mask - 1) {
    const int m = __builtin_ctz(mask);
    const CellId v = moves_.target(u, m);
    const std::uint32_t d = guidance_ ? guidance_->h(i, v, *tables_[i]) : distance(i, v);
    const std::uint64_t key = straight ? straight_key(m, d, du, goal, r)
                                       : (std::uint64_t(d) << 12) | ((r & 0x7F) << 4) | std::uint64_t(m);
    r >>= 7;
    int k = count++;
    for (; k > 0 && keys[k - 1] > key; --k) keys[k] = keys[k - 1];
    keys[k] = key;
  }

  const int swapper =
      options_.swap && count > 1 ? swap_partner(i, moves_.target(u, int(keys[0] & 0xF)),
                                                moves_.target(u, int(keys[count - 1] & 0xF)))
                                 : -1;
  if (swapper >= 0) std::reverse(keys, keys + count);

  for (int c = 0; c < count; ++c) {
    const int m = int(keys[c] & 0xF);
    const CellId v = moves_.target(u, m);
    if (occupied_next_[v] != -1) continue;  // vertex conflict
    const std::int32_t k = occupied_now_[v];
    if (k >= 0 && k != i && next_[k] == u) continue;  // swap conflict
    const int push = k != i && k >= 0 && next_[k] == kNoCell ? k : -1;
    if (options_.disk_rule && !disk_safe(i, m, push, -1)) {
      // Unsafe only because the agent that pushed us follows? It may wait.
      if (waiter < 0 || !disk_safe(i, m, push, waiter)) continue;
      wait(waiter);
      waiter = -1;
    }
    next_[i] = v;
    next_move_[i] = std::uint8_t(m);
    occupied_next_[v] = i;
    if (k < 0 || k == i || next_[k] != kNoCell) {
      if (v == u && !pushed && options_.clearing) clear_way(i, keys, c);
      if (c == 0 && swapper >= 0 && v != u) pull(swapper, u);
      return true;
    }
    if (plan(k, pushed || !options_.waiting ? -1 : i)) {  // priority inheritance
      if (c == 0 && swapper >= 0 && next_[i] != u) pull(swapper, u);
      return true;
    }
    if (next_[i] == u) return true;  // k asked us to wait, and we do
    // k failed and stays at v (it now holds v in occupied_next_): backtrack.
  }
  // Stay. If pushed, the pusher tries its next candidate (if a constraint
  // took u, the whole call fails: see next()).
  next_[i] = u;
  next_move_[i] = kStay;
  occupied_next_[u] = i;
  failed_[i] = 1;
  if (!pushed && options_.clearing) clear_way(i, keys, count);
  return false;
}

// `w` (not pushed, tentatively moving into the cell of the agent it pushed)
// stays instead and keeps that cell empty. Everything fixed since w's move
// is a failed subtree, so standing still is as safe for w as before it moved.
void Pibt::wait(int w) {
  ghosts_[ghost_count_++] = next_[w];
  next_[w] = cur_[w];
  next_move_[w] = kStay;
  occupied_next_[cur_[w]] = w;
}

void Pibt::clear_way(int i, const std::uint64_t* keys, int before) {
  const CellId u = cur_[i];
  for (int c = 0; c < before; ++c) {
    const CellId v = moves_.target(u, int(keys[c] & 0xF));
    if (v == u) break;
    const std::int32_t k = occupied_now_[v];
    if (k < 0) continue;
    const bool unplanned = next_[k] == kNoCell && occupied_next_[v] == -1;
    const bool failed = failed_[k] && next_[k] == v && occupied_next_[v] == k;
    if (!unplanned && !failed) continue;
    // A failed agent's stay is only what "standing still" already promised
    // the agents checked against it, so it may plan again. v stays empty.
    next_[k] = kNoCell;
    failed_[k] = 0;
    occupied_next_[v] = i;
    ghosts_[ghost_count_++] = v;
    plan(k, -1);
    return;
  }
}

}  // namespace taut::pibt8
