#pragma once
// Boxes in OctoMap key space. A key is the index of a finest-depth voxel
// along one axis; voxel k spans [(k - kCentre) * res, (k - kCentre + 1) * res)
// where kCentre = 2^(depth - 1). A leaf at depth d covers 2^(16 - d) keys per
// axis. Working in keys keeps every comparison exact.
#include <algorithm>
#include <cmath>

#include <octomap/OcTree.h>

namespace taut::octomap_slice {

// Inclusive range of keys along one axis.
struct KeyRange {
  int lo = 0;
  int hi = -1;
  bool empty() const { return hi < lo; }
  int size() const { return empty() ? 0 : hi - lo + 1; }
  KeyRange clipped(const KeyRange& o) const { return {std::max(lo, o.lo), std::min(hi, o.hi)}; }
};

struct KeyBox {
  KeyRange x, y, z;
  bool empty() const { return x.empty() || y.empty() || z.empty(); }
  KeyBox clipped(const KeyBox& o) const { return {x.clipped(o.x), y.clipped(o.y), z.clipped(o.z)}; }
};

// The half-open metric interval [lo, hi) as the keys of the voxels that
// overlap it. Bounds within 1e-6 voxel of a voxel face snap to that face, so
// 1.8 m at 5 cm ends exactly at voxel 35 whatever the rounding of 1.8 / 0.05.
inline KeyRange keys_overlapping(double lo, double hi, double resolution, int centre_key) {
  constexpr double kSnap = 1e-6;
  if (!(lo < hi)) return {};
  const double a = std::floor(lo / resolution + kSnap);
  const double b = std::max(a, std::ceil(hi / resolution - kSnap) - 1.0);  // never empty
  const double last = 2.0 * centre_key - 1.0;  // keys outside [0, last] do not exist
  KeyRange r;
  r.lo = static_cast<int>(std::clamp(a + centre_key, 0.0, last + 1.0));
  r.hi = static_cast<int>(std::clamp(b + centre_key, -1.0, last));
  return r;
}

// The keys covered by the leaf an iterator points at.
template <class Iterator>
KeyBox leaf_box(const Iterator& it, unsigned tree_depth) {
  const int size = 1 << (tree_depth - it.getDepth());
  const int half = size >> 1;  // the key of a leaf is its centre (its low corner at full depth)
  const octomap::OcTreeKey& k = it.getKey();
  auto range = [&](int c) { return KeyRange{c - half, c - half + size - 1}; };
  return {range(k[0]), range(k[1]), range(k[2])};
}

// The valid key range of a tree: [0, 2^depth - 1].
inline KeyRange all_keys(const octomap::OcTree& tree) {
  return {0, (1 << tree.getTreeDepth()) - 1};
}

}  // namespace taut::octomap_slice
