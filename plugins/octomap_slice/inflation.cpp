// Inflation by an exact squared Euclidean distance transform (Felzenszwalb and
// Huttenlocher, "Distance Transforms of Sampled Functions", Theory of
// Computing 8, 2012): a column pass, then the lower envelope of parabolas
// along each row. Time and memory are linear in the cells whatever the radius.
#include "inflation.hpp"

#include <cmath>
#include <cstdint>
#include <limits>

#include "taut/core/status.hpp"

namespace taut::octomap_slice {

namespace {

constexpr std::int32_t kNone = std::numeric_limits<std::int32_t>::max();

// Squared distance along each row to the nearest column value g (kNone:
// none), written to d2; `v` and `z` are scratch of size w and w + 1.
void row_transform(const std::int32_t* g, int w, std::vector<int>& v, std::vector<double>& z,
                   std::vector<std::int64_t>& d2) {
  auto f = [&](int q) { return static_cast<std::int64_t>(g[q]) * g[q]; };
  int k = -1;
  for (int q = 0; q < w; ++q) {
    if (g[q] == kNone) continue;
    const double fq = static_cast<double>(f(q)) + static_cast<double>(q) * q;
    double s = 0.0;
    while (k >= 0) {
      const int p = v[k];
      s = (fq - (static_cast<double>(f(p)) + static_cast<double>(p) * p)) / (2.0 * (q - p));
      if (s > z[k]) break;
      --k;
    }
    ++k;
    v[k] = q;
    z[k] = k == 0 ? -std::numeric_limits<double>::infinity() : s;
    z[k + 1] = std::numeric_limits<double>::infinity();
  }
  for (int x = 0, j = 0; x < w; ++x) {
    if (k < 0) {
      d2[x] = std::numeric_limits<std::int64_t>::max();
      continue;
    }
    while (z[j + 1] < x) ++j;
    const std::int64_t dx = x - v[j];
    d2[x] = dx * dx + f(v[j]);
  }
}

}  // namespace

std::size_t inflate_obstacles(Grid& grid, const std::vector<CellState>& states, double radius,
                              const Deadline& deadline) {
  if (!(radius > 0.0)) return 0;
  const double limit = radius * radius + 1e-9;
  const int w = grid.width();
  const int h = grid.height();
  auto stop_if_late = [&](int row) {
    if ((row & 63) == 0 && deadline.expired())
      throw Error(deadline.cancelled() ? Code::Cancelled : Code::Timeout,
                  "inflation stopped by the deadline");
  };

  // Column pass: vertical distance to the nearest occupied cell.
  std::vector<std::int32_t> g(grid.size(), kNone);
  for (int x = 0; x < w; ++x) {
    if ((x & 63) == 0) stop_if_late(0);
    std::int32_t last = kNone;  // row of the last occupied cell above
    for (int y = 0; y < h; ++y) {
      if (states[grid.id(x, y)] == CellState::Occupied) last = y;
      if (last != kNone) g[grid.id(x, y)] = y - last;
    }
    last = kNone;
    for (int y = h - 1; y >= 0; --y) {
      if (states[grid.id(x, y)] == CellState::Occupied) last = y;
      if (last != kNone) {
        std::int32_t& d = g[grid.id(x, y)];
        d = std::min(d, last - y);
      }
    }
  }

  std::vector<int> v(w);
  std::vector<double> z(w + 1);
  std::vector<std::int64_t> d2(w);
  std::size_t count = 0;
  for (int y = 0; y < h; ++y) {
    stop_if_late(y);
    row_transform(&g[grid.id(0, y)], w, v, z, d2);
    for (int x = 0; x < w; ++x) {
      if (d2[x] == 0 || static_cast<double>(d2[x]) > limit) continue;  // occupied, or too far
      ++count;
      grid.set_blocked(x, y, true);
      grid.set_unknown(x, y, false);
    }
  }
  return count;
}

}  // namespace taut::octomap_slice
