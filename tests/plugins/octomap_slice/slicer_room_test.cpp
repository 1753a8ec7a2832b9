// Slices of the synthetic room (synthetic_room.hpp), with every expected
// count worked out by hand from the room's construction.
#include <gtest/gtest.h>

#include "octree_slicer.hpp"
#include "synthetic_room.hpp"
#include "taut/core/status.hpp"

namespace taut::octomap_slice {
namespace {

using testing::Room;

OctreeFile room() { return adopt_octree(Room::build(), "room"); }

Slice slice_band(double z_min, double z_max, SliceOptions o = {}) {
  o.z_min = z_min;
  o.z_max = z_max;
  return slice_octree(room(), o);
}

std::size_t blocked(const Grid& g) { return g.size() - g.free_count(); }
std::size_t unknown(const Grid& g) {
  std::size_t n = 0;
  for (int y = 0; y < g.height(); ++y)
    for (int x = 0; x < g.width(); ++x) n += g.unknown(x, y) ? 1 : 0;
  return n;
}

TEST(OctomapSliceRoom, BlockIsOnePrunedLeaf) {
  auto tree = Room::build();
  // The 4 x 4 x 4 block is a single leaf at depth 14 (4 voxels wide).
  octomap::OcTreeNode* node = tree->search(Room::key(12, 4, 0), 14);
  ASSERT_NE(node, nullptr);
  EXPECT_FALSE(tree->nodeHasChildren(node));
  EXPECT_TRUE(tree->isNodeOccupied(node));
}

TEST(OctomapSliceRoom, GridSizeAndWorldFrame) {
  const Slice s = slice_band(0.1, 1.8);
  EXPECT_EQ(s.grid.width(), Room::kWidth);
  EXPECT_EQ(s.grid.height(), Room::kHeight);
  EXPECT_NEAR(s.grid.frame.origin_x, -0.8, 1e-12);
  EXPECT_NEAR(s.grid.frame.origin_y, 0.4, 1e-12);
  EXPECT_NEAR(s.grid.frame.resolution, 0.1, 1e-12);
}

TEST(OctomapSliceRoom, BodyBandBlocksWallsTableAndBlockButNotTheOverhang) {
  // z 0.1-1.8 m is voxels 1..17: walls 60 + table 12 + block 16 = 88
  // occupied; the overhang (voxels 18..19) starts where the band ends.
  const Slice s = slice_band(0.1, 1.8);
  EXPECT_EQ(s.counts.occupied, 88u);
  EXPECT_EQ(s.counts.unknown, 9u);
  EXPECT_EQ(s.counts.free, 240u - 88u - 9u);
  EXPECT_EQ(blocked(s.grid), 88u + 9u);  // unknown plans as blocked by default
  EXPECT_EQ(unknown(s.grid), 9u);
  EXPECT_FALSE(s.grid.blocked(9, 11 - 7));  // under the overhang
}

TEST(OctomapSliceRoom, TallerBandAlsoBlocksTheOverhang) {
  const Slice s = slice_band(0.1, 2.0);
  EXPECT_EQ(s.counts.occupied, 88u + 12u);
  EXPECT_EQ(s.counts.free, 240u - 100u - 9u);
}

TEST(OctomapSliceRoom, BandAboveTheTableSeesOnlyWalls) {
  // The table top spans [0.7, 0.8) and the block [0, 0.4): neither meets [0.8, 1.8).
  const Slice s = slice_band(0.8, 1.8);
  EXPECT_EQ(s.counts.occupied, 60u);
  EXPECT_EQ(s.counts.unknown, 9u);
  EXPECT_EQ(s.counts.free, 171u);
}

TEST(OctomapSliceRoom, ThinBandInsideOneVoxelLayer) {
  const Slice s = slice_band(0.75, 0.76);  // only voxel layer 7: walls and table
  EXPECT_EQ(s.counts.occupied, 72u);
  EXPECT_EQ(s.counts.free, 159u);
}

TEST(OctomapSliceRoom, BandAboveTheTreeIsAllUnknown) {
  const Slice s = slice_band(5.0, 6.0);
  EXPECT_EQ(s.counts.unknown, 240u);
  EXPECT_EQ(blocked(s.grid), 240u);
  SliceOptions o;
  o.unknown = UnknownPolicy::Free;
  const Slice f = slice_band(5.0, 6.0, o);
  EXPECT_EQ(f.grid.free_count(), 240u);
  EXPECT_EQ(unknown(f.grid), 240u);
}

TEST(OctomapSliceRoom, CellsLandWhereTheWorldIs) {
  // Row 0 is the largest y: voxel row iy is grid row 11 - iy.
  const Slice s = slice_band(0.1, 1.8);
  const Grid& g = s.grid;
  for (int iy = 0; iy < Room::kHeight; ++iy) {
    for (int ix = 0; ix < Room::kWidth; ++ix) {
      const bool occupied = Room::wall(ix, iy) || Room::table(ix, iy, 7) || Room::block(ix, iy, 1);
      const int row = Room::kHeight - 1 - iy;
      EXPECT_EQ(s.states[g.id(ix, row)] == CellState::Occupied, occupied) << ix << "," << iy;
      EXPECT_EQ(g.unknown(ix, row), Room::unknown(ix, iy)) << ix << "," << iy;
    }
  }
  // The frame maps the table's cell back onto the table in the octree.
  auto tree = Room::build();
  const int x = 3, y = Room::kHeight - 1 - 2;
  octomap::OcTreeNode* n = tree->search(g.world_x(x), g.world_y(y), 0.75);
  ASSERT_NE(n, nullptr);
  EXPECT_TRUE(tree->isNodeOccupied(n));
  EXPECT_NEAR(g.world_x(x), -0.8 + 0.35, 1e-12);
  EXPECT_NEAR(g.world_y(y), 0.4 + 0.25, 1e-12);
}

TEST(OctomapSliceRoom, CoarserCellsCoverTwoByTwoVoxels) {
  // 10 x 6 cells: border 28, table 3 x 2, block 2 x 2 occupied; only the
  // cell of voxels x 16..17, y 2..3 is wholly unknown.
  SliceOptions o;
  o.cell_voxels = 2;
  const Slice s = slice_band(0.1, 1.8, o);
  EXPECT_EQ(s.grid.width(), 10);
  EXPECT_EQ(s.grid.height(), 6);
  EXPECT_NEAR(s.grid.frame.resolution, 0.2, 1e-12);
  EXPECT_EQ(s.counts.occupied, 38u);
  EXPECT_EQ(s.counts.unknown, 1u);
  EXPECT_EQ(s.counts.free, 21u);
  EXPECT_TRUE(s.grid.unknown(8, 6 - 1 - 1));
}

TEST(OctomapSliceRoom, MinOccupiedDropsThinColumns) {
  // Occupied voxels per column in z 0.1-1.8: table 1, block 3, walls 17.
  SliceOptions o;
  o.min_occupied = 2;
  Slice s = slice_band(0.1, 1.8, o);
  EXPECT_EQ(s.counts.occupied, 76u);  // the table is gone; its cells are seen free
  EXPECT_EQ(s.counts.free, 155u);
  o.min_occupied = 4;
  s = slice_band(0.1, 1.8, o);
  EXPECT_EQ(s.counts.occupied, 60u);
  o.min_occupied = 17;
  s = slice_band(0.1, 1.8, o);
  EXPECT_EQ(s.counts.occupied, 60u);
  o.min_occupied = 18;  // walls dropped too; nothing free was seen there, so unknown
  s = slice_band(0.1, 1.8, o);
  EXPECT_EQ(s.counts.occupied, 0u);
  EXPECT_EQ(s.counts.unknown, 69u);
  EXPECT_EQ(s.counts.free, 171u);
}

TEST(OctomapSliceRoom, UnknownFreePlansUnknownCellsAsFree) {
  SliceOptions o;
  o.unknown = UnknownPolicy::Free;
  const Slice s = slice_band(0.1, 1.8, o);
  EXPECT_EQ(blocked(s.grid), 88u);
  EXPECT_EQ(unknown(s.grid), 9u);
  EXPECT_FALSE(s.grid.blocked(17, 11 - 2));
}

TEST(OctomapSliceRoom, InflationByOneCell) {
  // Radius 0.1 m = one cell: the 4-neighbours of occupied cells. New cells:
  // table ring 14, block ring 16, ring inside the walls 52, less the 4 the
  // table ring shares with the wall ring = 78; 5 of them were unknown
  // (x 16..18 of row y 1 and y 1..3 of column x 18).
  SliceOptions o;
  o.inflate = 0.1;
  Slice s = slice_band(0.1, 1.8, o);
  EXPECT_EQ(s.counts.inflated, 78u);
  EXPECT_EQ(unknown(s.grid), 4u);
  EXPECT_EQ(blocked(s.grid), 88u + 78u + 4u);
  o.unknown = UnknownPolicy::Free;
  s = slice_band(0.1, 1.8, o);
  EXPECT_EQ(blocked(s.grid), 88u + 78u);
}

TEST(OctomapSliceRoom, CropToAWindow) {
  // x [-0.6, 0.2) is voxels 2..9, y [0.5, 1.0) voxels 1..5: the table only.
  SliceOptions o;
  o.min_x = -0.6;
  o.max_x = 0.2;
  o.min_y = 0.5;
  o.max_y = 1.0;
  const Slice s = slice_band(0.1, 1.8, o);
  EXPECT_EQ(s.grid.width(), 8);
  EXPECT_EQ(s.grid.height(), 5);
  EXPECT_NEAR(s.grid.frame.origin_x, -0.6, 1e-12);
  EXPECT_NEAR(s.grid.frame.origin_y, 0.5, 1e-12);
  EXPECT_EQ(s.counts.occupied, 12u);
  EXPECT_EQ(s.counts.free, 28u);
  EXPECT_EQ(s.counts.unknown, 0u);
  // Table voxel (3, 2) is crop column 1, crop row 4 - 1 = 3.
  EXPECT_TRUE(s.grid.blocked(1, 3));
}

TEST(OctomapSliceRoom, CropBeyondTheTreeAddsUnknownCells) {
  SliceOptions o;
  o.min_x = -2.0;  // 12 voxel columns left of the room
  const Slice s = slice_band(0.1, 1.8, o);
  EXPECT_EQ(s.grid.width(), 32);
  EXPECT_EQ(s.counts.occupied, 88u);
  EXPECT_EQ(s.counts.unknown, 9u + 12u * 12u);
}

TEST(OctomapSliceRoom, CropOutsideTheAddressableRangeIsRefused) {
  SliceOptions o;
  o.min_x = 1e6;
  try {
    slice_band(0.1, 1.8, o);
    FAIL() << "expected an error";
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), Code::ConfigError);
  }
}

TEST(OctomapSliceRoom, ResolutionMultiples) {
  EXPECT_EQ(resolution_multiple(0.0, 0.1), 1);
  EXPECT_EQ(resolution_multiple(0.1, 0.1), 1);
  EXPECT_EQ(resolution_multiple(0.2, 0.1), 2);
  EXPECT_EQ(resolution_multiple(0.3, 0.1), 3);  // 0.3 / 0.1 is 2.9999999999999996
  EXPECT_EQ(resolution_multiple(0.16, 0.08), 2);
  EXPECT_FALSE(resolution_multiple(0.15, 0.1));
  EXPECT_FALSE(resolution_multiple(0.05, 0.1));
  EXPECT_FALSE(resolution_multiple(-0.1, 0.1));
}

}  // namespace
}  // namespace taut::octomap_slice
