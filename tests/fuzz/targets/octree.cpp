// OctoMap .bt and .ot files (plugins/octomap_slice/octree_file.cpp), then the
// default slice of what was read.
#include <string>

#include "fuzz_target.hpp"
#include "octree_file.hpp"
#include "octree_slicer.hpp"

TAUT_FUZZ_TARGET(octree) {
  const auto file = taut::octomap_slice::parse_octree(std::string(data), "fuzz.bt");
  (void)taut::octomap_slice::slice_octree(file, taut::octomap_slice::SliceOptions{});
}
