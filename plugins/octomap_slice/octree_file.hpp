#pragma once
// Reading OctoMap files: binary `.bt` (OcTree::readBinary) and full `.ot`
// (AbstractOcTree::read, which must yield an OcTree). The format is told by
// the file's first line, not its extension. Every failure throws
// taut::Error(InputError) with one line naming the file. While OctoMap reads,
// the process's stderr is diverted (OctoMap prints progress and errors there),
// and what other threads write to stderr during a load is lost.
#include <memory>
#include <string>

#include <octomap/OcTree.h>

#include "key_box.hpp"

namespace taut::octomap_slice {

struct OctreeFile {
  std::string path;
  std::unique_ptr<octomap::OcTree> tree;
  // The x and y keys spanned by all leaves (every depth, every height).
  KeyRange x_keys;
  KeyRange y_keys;
};

OctreeFile load_octree(const std::string& path);

// The same from a file's bytes already in memory; `label` names it in errors.
// Before OctoMap allocates anything, the header's node count and the nodes the
// data really holds are checked against the memory limit (taut/io/
// memory_limit.hpp), and data that ends early or nests deeper than the tree's
// 16 levels is refused.
OctreeFile parse_octree(const std::string& bytes, const std::string& label);

// Takes ownership of a tree built in memory; throws InputError if it is empty.
OctreeFile adopt_octree(std::unique_ptr<octomap::OcTree> tree, std::string label);

}  // namespace taut::octomap_slice
