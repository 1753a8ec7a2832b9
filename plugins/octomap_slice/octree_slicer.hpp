#pragma once
// Projects a height band of an OctoMap onto a 2-D occupancy grid.
//
// The anchor is octomap_server's projected map (Hornung, Wurm, Bennewitz,
// Stachniss, Burgard: "OctoMap: An Efficient Probabilistic 3D Mapping
// Framework Based on Octrees", Autonomous Robots 34(3), 2013), with three
// differences: every leaf's whole footprint is rasterised (a pruned leaf
// covers many cells; projecting leaf centres loses some of the occupied
// cells), the band is tested by voxel overlap rather than by the leaf centre,
// and unknown space stays unknown instead of becoming free.
//
// One pass over the leaves that meet the band's bounding box
// (leaf_bbx_iterator). Each leaf is clipped to the box and the band; a cell
// sums the occupied voxel volume (in finest voxels) over its column, and
// remembers whether any free voxel of the band covers it. Then a cell is
//   occupied  if that volume is at least min_occupied,
//   free      otherwise, if some free voxel of the band covers it,
//   unknown   otherwise (occupied voxels below min_occupied are dropped as
//             noise, not counted as observations).
#include <cstdint>
#include <optional>
#include <vector>

#include "cell_state.hpp"
#include "octree_file.hpp"
#include "taut/core/deadline.hpp"
#include "taut/core/grid.hpp"

namespace taut::octomap_slice {

struct SliceOptions {
  double z_min = 0.1;  // metres; the band is [z_min, z_max)
  double z_max = 1.8;
  int cell_voxels = 1;  // cell edge in finest voxels (resolution / octree resolution)
  UnknownPolicy unknown = UnknownPolicy::Blocked;
  double inflate = 0.0;  // metres; disk around every occupied cell
  int min_occupied = 1;  // finest occupied voxels a cell's column needs to be occupied
  // Crop in metres, half-open [min, max); absent bounds follow the tree.
  std::optional<double> min_x, max_x, min_y, max_y;
};

struct SliceCounts {
  std::size_t occupied = 0;
  std::size_t free = 0;
  std::size_t unknown = 0;   // as sliced, before inflation
  std::size_t inflated = 0;  // free or unknown cells blocked by inflation
};

struct Slice {
  Grid grid;                      // blocked, unknown flags and world frame
  std::vector<CellState> states;  // per CellId, before inflation
  SliceCounts counts;
};

// Throws Error(ConfigError) when the crop leaves no cell or the grid would be
// too large, Error(Timeout) or Error(Cancelled) when the deadline passes.
Slice slice_octree(const OctreeFile& file, const SliceOptions& options,
                   const Deadline& deadline = Deadline::never());

// resolution / tree_resolution when it is a whole number >= 1 (within 1e-6),
// nothing otherwise. A resolution of 0 means the tree's own.
std::optional<int> resolution_multiple(double resolution, double tree_resolution);

}  // namespace taut::octomap_slice
