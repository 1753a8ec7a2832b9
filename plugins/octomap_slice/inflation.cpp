#include "inflation.hpp"

#include <cmath>

namespace taut::octomap_slice {

std::size_t inflate_obstacles(Grid& grid, const std::vector<CellState>& states, double radius) {
  if (!(radius > 0.0)) return 0;
  const int reach = static_cast<int>(std::floor(radius + 1e-9));
  const double limit = radius * radius + 1e-9;
  struct Offset {
    int dx, dy;
  };
  std::vector<Offset> disk;
  for (int dy = -reach; dy <= reach; ++dy) {
    for (int dx = -reach; dx <= reach; ++dx) {
      if ((dx != 0 || dy != 0) && dx * dx + dy * dy <= limit) disk.push_back({dx, dy});
    }
  }

  const int w = grid.width();
  const int h = grid.height();
  auto occupied = [&](int x, int y) { return states[grid.id(x, y)] == CellState::Occupied; };
  auto on_edge = [&](int x, int y) {  // has a non-occupied 8-neighbour inside the grid
    for (int dy = -1; dy <= 1; ++dy) {
      for (int dx = -1; dx <= 1; ++dx) {
        if (grid.in_bounds(x + dx, y + dy) && !occupied(x + dx, y + dy)) return true;
      }
    }
    return false;
  };

  std::vector<std::uint8_t> stamped(grid.size(), 0);
  std::size_t count = 0;
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      if (!occupied(x, y) || !on_edge(x, y)) continue;
      for (const Offset& o : disk) {
        const int nx = x + o.dx;
        const int ny = y + o.dy;
        if (!grid.in_bounds(nx, ny) || occupied(nx, ny)) continue;
        const CellId c = grid.id(nx, ny);
        if (stamped[c]) continue;
        stamped[c] = 1;
        ++count;
        grid.set_blocked(nx, ny, true);
        grid.set_unknown(nx, ny, false);
      }
    }
  }
  return count;
}

}  // namespace taut::octomap_slice
