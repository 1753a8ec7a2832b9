#pragma once
// A small octree built voxel by voxel, whose slices the tests count by hand.
//
// Resolution 0.1 m. Voxel (ix, iy, iz) spans [ix, ix + 1) x [iy, iy + 1) x
// [iz, iz + 1) tenths of a metre, shifted by (kOffsetX, kOffsetY) voxels, so
// the room's outer corner is at (-0.8, 0.4) m. The room is 20 x 12 voxels,
// 2 m high (iz 0..19):
//   walls     ix = 0 or 19, iy = 0 or 11, every iz               60 columns
//   table     ix 3..6,   iy 2..4,  iz 7      (0.7-0.8 m)          12 columns
//   overhang  ix 8..10,  iy 6..9,  iz 18..19 (1.8-2.0 m)          12 columns
//   block     ix 12..15, iy 4..7,  iz 0..3   (0-0.4 m), a 4 x 4 x 4 cube
//             aligned to the tree, so it prunes into one depth-14 leaf
//   unknown   ix 16..18, iy 1..3, every iz: never observed         9 columns
//   free      every other voxel of the room.
#include <memory>

#include <octomap/OcTree.h>

namespace taut::octomap_slice::testing {

struct Room {
  static constexpr double kResolution = 0.1;
  static constexpr int kWidth = 20;   // voxels along x
  static constexpr int kHeight = 12;  // voxels along y
  static constexpr int kLayers = 20;  // voxels along z
  static constexpr int kOffsetX = -8;
  static constexpr int kOffsetY = 4;

  static bool wall(int ix, int iy) { return ix == 0 || ix == kWidth - 1 || iy == 0 || iy == kHeight - 1; }
  static bool table(int ix, int iy, int iz) { return ix >= 3 && ix <= 6 && iy >= 2 && iy <= 4 && iz == 7; }
  static bool overhang(int ix, int iy, int iz) {
    return ix >= 8 && ix <= 10 && iy >= 6 && iy <= 9 && iz >= 18;
  }
  static bool block(int ix, int iy, int iz) {
    return ix >= 12 && ix <= 15 && iy >= 4 && iy <= 7 && iz <= 3;
  }
  static bool unknown(int ix, int iy) { return ix >= 16 && ix <= 18 && iy >= 1 && iy <= 3; }

  static octomap::OcTreeKey key(int ix, int iy, int iz);
  static std::unique_ptr<octomap::OcTree> build();
};

}  // namespace taut::octomap_slice::testing
