#include "synthetic_room.hpp"

namespace taut::octomap_slice::testing {

octomap::OcTreeKey Room::key(int ix, int iy, int iz) {
  constexpr int kCentre = 1 << 15;
  return octomap::OcTreeKey(kCentre + kOffsetX + ix, kCentre + kOffsetY + iy, kCentre + iz);
}

std::unique_ptr<octomap::OcTree> Room::build() {
  auto tree = std::make_unique<octomap::OcTree>(kResolution);
  for (int iz = 0; iz < kLayers; ++iz) {
    for (int iy = 0; iy < kHeight; ++iy) {
      for (int ix = 0; ix < kWidth; ++ix) {
        if (unknown(ix, iy)) continue;
        const bool occupied = wall(ix, iy) || table(ix, iy, iz) || overhang(ix, iy, iz) || block(ix, iy, iz);
        tree->updateNode(key(ix, iy, iz), occupied);
      }
    }
  }
  tree->prune();
  return tree;
}

}  // namespace taut::octomap_slice::testing
