#pragma once
// Inside the runner: where idle agents wait. An idle agent standing where
// others need to be (an errand cell of an open task, a cell another agent is
// heading for) or in a one-wide aisle moves to the nearest cell that is none
// of these and that no other agent holds or is heading for.
#include <cstdint>
#include <vector>

#include "taut/runtime/grid_distances.hpp"

namespace taut {

class Parking {
 public:
  explicit Parking(const Grid& grid);

  // Cells that agents need this window (goals, errands): counted, so that
  // they can be added and removed as goals change.
  void need(CellId c, int delta) { needed_[c] += delta; }
  bool in_the_way(CellId c) const { return needed_[c] > 0 || aisle_[c]; }
  bool aisle(CellId c) const { return aisle_[c] != 0; }

  // A parking cell for an idle agent at `from`, or `from` if it is fine
  // where it is or nothing suitable is within `radius` cells. `taken(c)`
  // says whether another agent holds or targets c.
  template <class Taken>
  CellId choose(GridDistances& d, CellId from, Taken taken, float radius) {
    if (!in_the_way(from)) return from;
    const CellId c = d.nearest(
        from, [&](CellId c) { return !in_the_way(c) && (c == from || !taken(c)); }, radius);
    return c == kNoCell ? from : c;
  }

 private:
  std::vector<std::int32_t> needed_;
  std::vector<std::uint8_t> aisle_;
};

}  // namespace taut
