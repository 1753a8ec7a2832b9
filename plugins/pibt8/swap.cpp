// PIBT's swap operation (Okumura, IJCAI 2023), see pibt.hpp: deciding when
// two agents must pass each other along a one-wide passage, and the pull.
#include "pibt.hpp"

namespace taut::pibt8 {

// The passage's shape: the cells a move joins either way (with one-way
// corridors the moves out of a cell are fewer than its open sides).
std::uint32_t Pibt::sides(CellId c) const {
  return std::uint32_t(moves_.mask(c) | moves_.reverse_mask(c)) & ~1u;
}

CellId Pibt::passage_next(CellId behind, CellId from, int& exits) const {
  CellId next = kNoCell;
  exits = 0;
  for (std::uint32_t mask = sides(from); mask != 0; mask &= mask - 1) {
    const CellId w = moves_.target(from, __builtin_ctz(mask));
    if (w == behind) continue;
    // A dead end holding an agent at its goal is no way out.
    const std::int32_t a = occupied_now_[w];
    if (a >= 0 && goal_[a] == w && __builtin_popcount(sides(w)) == 1) continue;
    next = w;
    ++exits;
  }
  return next;
}

// True iff the pusher (at pusher_cell, wanting puller_cell) cannot get past
// the puller before the passage ahead opens, and swapping helps both.
bool Pibt::swap_required(int pusher, int puller, CellId pusher_cell, CellId puller_cell) const {
  // Distances to the pusher's goal fall strictly along the walk: it ends.
  while (distance(pusher, puller_cell) < distance(pusher, pusher_cell)) {
    int exits = 0;
    const CellId next = passage_next(pusher_cell, puller_cell, exits);
    if (exits >= 2) return false;  // room to pass each other here
    if (exits == 0) break;         // a dead end
    pusher_cell = puller_cell;
    puller_cell = next;
  }
  // The puller wants to go where the pusher came from, and the pusher gains.
  return distance(puller, pusher_cell) < distance(puller, puller_cell) &&
         (distance(pusher, pusher_cell) == 0 ||
          distance(pusher, puller_cell) < distance(pusher, pusher_cell));
}

// True iff backing away from the puller along the passage reaches a cell
// with a second way out (where the two can pass) before a dead end.
bool Pibt::swap_possible(CellId pusher_cell, CellId puller_cell) const {
  const CellId origin = pusher_cell;
  while (puller_cell != origin) {  // a ring leads back: no
    int exits = 0;
    const CellId next = passage_next(pusher_cell, puller_cell, exits);
    if (exits >= 2) return true;
    if (exits == 0) return false;
    pusher_cell = puller_cell;
    puller_cell = next;
  }
  return false;
}

int Pibt::swap_partner(int i, CellId best, CellId back) const {
  const CellId u = cur_[i];
  if (best == u) return -1;
  const int j = find_swap_partner(i, best);
  if (j < 0 || !options_.disk_rule) return j;
  // Backing into `back` while j follows into u must itself be disk-safe
  // (not so for large disks where the way turns), else i would only back
  // away without pulling j.
  const CellId from = cur_[j];
  const int mj = move_index(moves_.x_of(u) - moves_.x_of(from), moves_.y_of(u) - moves_.y_of(from));
  const int mi = move_index(moves_.x_of(back) - moves_.x_of(u), moves_.y_of(back) - moves_.y_of(u));
  const int offset = MoveTable::offset_index(moves_.x_of(from) - moves_.x_of(u),
                                             moves_.y_of(from) - moves_.y_of(u));
  return collisions_.collide(offset, mi, mj) ? -1 : j;
}

int Pibt::find_swap_partner(int i, CellId best) const {
  const CellId u = cur_[i];
  const std::int32_t j = occupied_now_[best];
  // i wants j's cell and j wants i's: i backs away pulling j (swap_possible
  // walks from j's cell through i's, the way i will back up). Only if j may
  // move into u at all (one-way corridors).
  if (j >= 0 && next_[j] == kNoCell && can_enter(best, u) && swap_required(i, j, u, best) &&
      swap_possible(best, u))
    return j;
  // Clearing the way: a neighbour k that, were i one step ahead in best,
  // would have to pass i along the passage from there; k will be pulled into
  // u, so only the cells that may move into u.
  for (std::uint32_t mask = moves_.reverse_mask(u) & ~1u; mask != 0; mask &= mask - 1) {
    const CellId w = moves_.target(u, __builtin_ctz(mask));
    const std::int32_t k = occupied_now_[w];
    if (k < 0 || w == best) continue;
    if (swap_required(k, i, u, best) && swap_possible(best, u)) return k;
  }
  return -1;
}

void Pibt::pull(int j, CellId v) {
  if (next_[j] != kNoCell || occupied_next_[v] != -1) return;
  const CellId from = cur_[j];
  if (!can_enter(from, v)) return;
  const int m = move_index(moves_.x_of(v) - moves_.x_of(from), moves_.y_of(v) - moves_.y_of(from));
  if (options_.disk_rule) {
    gather_neighbours(j);
    if (!disk_safe(j, m, -1, -1)) return;
  }
  next_[j] = v;
  next_move_[j] = std::uint8_t(m);
  occupied_next_[v] = j;
}

}  // namespace taut::pibt8
