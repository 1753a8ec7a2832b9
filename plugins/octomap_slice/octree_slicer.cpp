#include "octree_slicer.hpp"

#include <cmath>
#include <limits>
#include <string>

#include "inflation.hpp"
#include "taut/core/status.hpp"

namespace taut::octomap_slice {
namespace {

constexpr std::size_t kMaxCells = std::size_t{1} << 27;

// The grid's extent in keys: the tree's leaves, or the crop where given.
KeyRange extent(KeyRange tree_keys, const std::optional<double>& lo, const std::optional<double>& hi,
                double res, int centre) {
  KeyRange r = tree_keys;
  if (lo) r.lo = keys_overlapping(*lo, *lo + res, res, centre).lo;
  if (hi) r.hi = keys_overlapping(*hi - res, *hi, res, centre).hi;
  return r;
}

}  // namespace

std::optional<int> resolution_multiple(double resolution, double tree_resolution) {
  if (resolution == 0.0) return 1;
  if (!(resolution > 0.0) || !(tree_resolution > 0.0)) return std::nullopt;
  const double ratio = resolution / tree_resolution;
  const double whole = std::round(ratio);
  if (whole < 1.0 || whole > 4096.0 || std::abs(ratio - whole) > 1e-6 * whole) return std::nullopt;
  return static_cast<int>(whole);
}

Slice slice_octree(const OctreeFile& file, const SliceOptions& opt, const Deadline& deadline) {
  const octomap::OcTree& tree = *file.tree;
  const double res = tree.getResolution();
  const unsigned depth = tree.getTreeDepth();
  const int centre = 1 << (depth - 1);
  const int m = opt.cell_voxels;
  if (m < 1) throw Error(Code::ConfigError, "cell size must be a whole number of voxels");

  const KeyRange xs = extent(file.x_keys, opt.min_x, opt.max_x, res, centre);
  const KeyRange ys = extent(file.y_keys, opt.min_y, opt.max_y, res, centre);
  if (xs.empty() || ys.empty()) {
    throw Error(Code::ConfigError, file.path + ": the crop leaves no cell inside the octree's range");
  }
  const int w = (xs.size() + m - 1) / m;
  const int h = (ys.size() + m - 1) / m;
  if (static_cast<std::size_t>(w) * static_cast<std::size_t>(h) > kMaxCells) {
    throw Error(Code::ConfigError, file.path + ": a " + std::to_string(w) + " x " +
                                       std::to_string(h) + " grid is too large; crop it");
  }

  // The box the leaves are clipped to: the grid's columns times the band.
  const KeyRange all = all_keys(tree);
  const KeyBox box = KeyBox{{xs.lo, xs.lo + w * m - 1},
                            {ys.lo, ys.lo + h * m - 1},
                            keys_overlapping(opt.z_min, opt.z_max, res, centre)}
                         .clipped({all, all, all});

  const std::size_t cells = static_cast<std::size_t>(w) * h;
  std::vector<std::uint32_t> occupied_volume(cells, 0);
  std::vector<std::uint8_t> seen_free(cells, 0);
  if (!box.empty()) {
    const octomap::OcTreeKey lo(box.x.lo, box.y.lo, box.z.lo);
    const octomap::OcTreeKey hi(box.x.hi, box.y.hi, box.z.hi);
    std::size_t visited = 0;
    for (auto it = tree.begin_leafs_bbx(lo, hi), end = tree.end_leafs_bbx(); it != end; ++it) {
      if ((++visited & 4095u) == 0 && deadline.expired()) {
        throw Error(deadline.cancelled() ? Code::Cancelled : Code::Timeout,
                    file.path + ": slicing stopped by the deadline");
      }
      const KeyBox b = leaf_box(it, depth).clipped(box);
      if (b.empty()) continue;  // the iterator's overlap test is inclusive by one key
      const bool occupied = tree.isNodeOccupied(*it);
      const std::uint64_t nz = static_cast<std::uint64_t>(b.z.size());
      const int cx0 = (b.x.lo - xs.lo) / m, cx1 = (b.x.hi - xs.lo) / m;
      const int cy0 = (b.y.lo - ys.lo) / m, cy1 = (b.y.hi - ys.lo) / m;
      for (int cy = cy0; cy <= cy1; ++cy) {
        const std::size_t row = static_cast<std::size_t>(h - 1 - cy);  // row 0 is the largest y
        const KeyRange cell_y{ys.lo + cy * m, ys.lo + cy * m + m - 1};
        const std::uint64_t oy = static_cast<std::uint64_t>(b.y.clipped(cell_y).size());
        for (int cx = cx0; cx <= cx1; ++cx) {
          const std::size_t c = row * w + cx;
          if (!occupied) {
            seen_free[c] = 1;
            continue;
          }
          const KeyRange cell_x{xs.lo + cx * m, xs.lo + cx * m + m - 1};
          const std::uint64_t volume =
              occupied_volume[c] + static_cast<std::uint64_t>(b.x.clipped(cell_x).size()) * oy * nz;
          occupied_volume[c] = static_cast<std::uint32_t>(
              std::min<std::uint64_t>(volume, std::numeric_limits<std::uint32_t>::max()));
        }
      }
    }
  }

  Slice out{Grid(w, h), std::vector<CellState>(cells), {}};
  out.grid.name = file.path;
  auto nanometres = [](double v) { return std::round(v * 1e9) / 1e9; };  // -94 * 0.08 -> -7.52
  out.grid.frame.origin_x = nanometres((xs.lo - centre) * res);
  out.grid.frame.origin_y = nanometres((ys.lo - centre) * res);
  out.grid.frame.resolution = m * res;
  const auto min_occupied = static_cast<std::uint32_t>(std::max(1, opt.min_occupied));
  const bool unknown_blocks = opt.unknown == UnknownPolicy::Blocked;
  for (std::size_t c = 0; c < cells; ++c) {
    const int x = static_cast<int>(c % w);
    const int y = static_cast<int>(c / w);
    CellState& s = out.states[c];
    if (occupied_volume[c] >= min_occupied) {
      s = CellState::Occupied;
      out.grid.set_blocked(x, y, true);
      ++out.counts.occupied;
    } else if (seen_free[c]) {
      s = CellState::Free;
      ++out.counts.free;
    } else {
      s = CellState::Unknown;
      out.grid.set_blocked(x, y, unknown_blocks);
      out.grid.set_unknown(x, y, true);
      ++out.counts.unknown;
    }
  }
  if (opt.inflate > 0.0) {
    try {
      out.counts.inflated =
          inflate_obstacles(out.grid, out.states, opt.inflate / out.grid.frame.resolution, deadline);
    } catch (const Error& e) {
      throw Error(e.code(), file.path + ": " + e.what());
    }
  }
  return out;
}

}  // namespace taut::octomap_slice
