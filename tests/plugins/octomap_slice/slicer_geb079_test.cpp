// The real map maps/geb079.bt (FR-079 corridor, 8 cm voxels) against an
// independent brute-force slicer: for every cell, every finest voxel column
// inside it and every voxel layer meeting the band, OcTree::search at the
// voxel's centre, with the grid's extent taken from the tree's metric bounds.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "octree_slicer.hpp"
#include "taut/core/status.hpp"

namespace taut::octomap_slice {
namespace {

const char* kGeb079 = TAUT_SOURCE_DIR "/maps/geb079.bt";

struct Reference {
  int width = 0, height = 0;
  double origin_x = 0, origin_y = 0;
  std::vector<CellState> states;  // row 0 = largest y
  std::size_t occupied = 0, free = 0, unknown = 0;
};

Reference brute_force(const octomap::OcTree& tree, double z_min, double z_max, int m, int min_occupied) {
  double x0, y0, z0, x1, y1, z1;
  tree.getMetricMin(x0, y0, z0);
  tree.getMetricMax(x1, y1, z1);
  const double res = tree.getResolution();
  Reference r;
  const int voxels_x = static_cast<int>(std::lround((x1 - x0) / res));
  const int voxels_y = static_cast<int>(std::lround((y1 - y0) / res));
  r.width = (voxels_x + m - 1) / m;
  r.height = (voxels_y + m - 1) / m;
  r.origin_x = x0;
  r.origin_y = y0;
  std::vector<double> layers;  // centres of the voxel layers meeting [z_min, z_max)
  for (long k = std::lround(z0 / res) - 2; k <= std::lround(z1 / res) + 2; ++k) {
    const double lo = k * res, hi = lo + res;
    if (lo < z_max - 1e-9 && hi > z_min + 1e-9) layers.push_back(lo + res / 2);
  }
  r.states.resize(static_cast<std::size_t>(r.width) * r.height);
  for (int row = 0; row < r.height; ++row) {
    for (int col = 0; col < r.width; ++col) {
      int occupied = 0;
      bool seen_free = false;
      for (int b = 0; b < m; ++b) {
        for (int a = 0; a < m; ++a) {
          const double x = x0 + (col * m + a + 0.5) * res;
          const double y = y0 + ((r.height - 1 - row) * m + b + 0.5) * res;
          for (double z : layers) {
            const octomap::OcTreeNode* n = tree.search(x, y, z);
            if (n == nullptr) continue;
            if (tree.isNodeOccupied(n)) ++occupied; else seen_free = true;
          }
        }
      }
      CellState s = occupied >= min_occupied ? CellState::Occupied
                    : seen_free              ? CellState::Free
                                             : CellState::Unknown;
      r.states[static_cast<std::size_t>(row) * r.width + col] = s;
      (s == CellState::Occupied ? r.occupied : s == CellState::Free ? r.free : r.unknown) += 1;
    }
  }
  return r;
}

void expect_same(const Slice& s, const Reference& r) {
  ASSERT_EQ(s.grid.width(), r.width);
  ASSERT_EQ(s.grid.height(), r.height);
  EXPECT_NEAR(s.grid.frame.origin_x, r.origin_x, 1e-6);
  EXPECT_NEAR(s.grid.frame.origin_y, r.origin_y, 1e-6);
  std::size_t mismatches = 0;
  for (std::size_t c = 0; c < r.states.size(); ++c) mismatches += s.states[c] != r.states[c] ? 1 : 0;
  EXPECT_EQ(mismatches, 0u);
  EXPECT_EQ(s.counts.occupied, r.occupied);
  EXPECT_EQ(s.counts.free, r.free);
  EXPECT_EQ(s.counts.unknown, r.unknown);
}

class Geb079 : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { file_ = new OctreeFile(load_octree(kGeb079)); }
  static void TearDownTestSuite() {
    delete file_;
    file_ = nullptr;
  }
  static OctreeFile* file_;
};
OctreeFile* Geb079::file_ = nullptr;

TEST_F(Geb079, BodyBandMatchesBruteForce) {
  SliceOptions o;  // 0.1-1.8 m
  const Slice s = slice_octree(*file_, o);
  // The tree spans x [-8, 30.96], y [-7.52, 7.44] at 8 cm.
  EXPECT_EQ(s.grid.width(), 487);
  EXPECT_EQ(s.grid.height(), 187);
  EXPECT_DOUBLE_EQ(s.grid.frame.resolution, 0.08);
  const Reference r = brute_force(*file_->tree, 0.1, 1.8, 1, 1);
  expect_same(s, r);
  EXPECT_GT(r.occupied, 10000u);  // a real map, not an empty slice
  EXPECT_GT(r.free, 10000u);
  EXPECT_GT(r.unknown, 10000u);
}

TEST_F(Geb079, CoarseCellsAndMinOccupiedMatchBruteForce) {
  SliceOptions o;
  o.cell_voxels = 2;
  o.min_occupied = 3;
  expect_same(slice_octree(*file_, o), brute_force(*file_->tree, 0.1, 1.8, 2, 3));
  SliceOptions low;
  low.z_min = 0.3;
  low.z_max = 0.5;  // layers 3..6
  expect_same(slice_octree(*file_, low), brute_force(*file_->tree, 0.3, 0.5, 1, 1));
}

TEST_F(Geb079, ProjectingLeafCentresWouldLoseOccupiedCells) {
  // What a centre-only projection sees: pruned leaves in the band mark one
  // cell each. The footprint rasteriser must find strictly more.
  const Slice s = slice_octree(*file_, SliceOptions{});
  const octomap::OcTree& tree = *file_->tree;
  std::vector<std::uint8_t> hit(s.grid.size(), 0);
  std::size_t naive = 0;
  for (auto it = tree.begin_leafs(), end = tree.end_leafs(); it != end; ++it) {
    if (!tree.isNodeOccupied(*it) || !(it.getZ() >= 0.1 && it.getZ() < 1.8)) continue;
    const int x = static_cast<int>(std::floor((it.getX() - s.grid.frame.origin_x) / 0.08));
    const int row = s.grid.height() - 1 -
                    static_cast<int>(std::floor((it.getY() - s.grid.frame.origin_y) / 0.08));
    if (!s.grid.in_bounds(x, row) || hit[s.grid.id(x, row)]) continue;
    hit[s.grid.id(x, row)] = 1;
    ++naive;
  }
  EXPECT_LT(naive, s.counts.occupied);
  std::cout << "centre projection finds " << naive << " of " << s.counts.occupied
            << " occupied cells\n";
}

TEST_F(Geb079, ExpiredDeadlineStopsTheSlice) {
  std::atomic<bool> cancel{true};
  try {
    slice_octree(*file_, SliceOptions{}, Deadline::in_seconds(60, &cancel));
    FAIL() << "expected the slice to stop";
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), Code::Cancelled);
  }
  try {
    slice_octree(*file_, SliceOptions{}, Deadline::in_seconds(-1));
    FAIL() << "expected the slice to stop";
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), Code::Timeout);
  }
}

}  // namespace
}  // namespace taut::octomap_slice
