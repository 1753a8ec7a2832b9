#include "octree_file.hpp"

#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>

#include <octomap/AbstractOcTree.h>

#include "taut/core/status.hpp"

namespace taut::octomap_slice {
namespace {

const std::string kBinaryHeader = "# Octomap OcTree binary file";
const std::string kFullHeader = "# Octomap OcTree file";

[[noreturn]] void fail(const std::string& path, const std::string& message) {
  throw Error(Code::InputError, path + ": " + message);
}

// OctoMap reports problems (and progress) on the process's stderr, through
// both std::cerr and fprintf. While it reads, stderr goes to a temporary file
// so that its words end up in our one-line error instead of on the terminal.
class StderrCapture {
 public:
  StderrCapture() {
    std::cerr.flush();
    std::fflush(stderr);
    file_ = std::tmpfile();
    saved_ = file_ ? ::dup(STDERR_FILENO) : -1;
    if (saved_ >= 0) ::dup2(::fileno(file_), STDERR_FILENO);
  }
  ~StderrCapture() {
    restore();
    if (file_) std::fclose(file_);
  }
  StderrCapture(const StderrCapture&) = delete;
  StderrCapture& operator=(const StderrCapture&) = delete;

  // The first line OctoMap flagged as an error, without its prefix.
  std::string first_error() {
    restore();
    if (!file_) return {};
    std::rewind(file_);
    char line[512];
    while (std::fgets(line, sizeof line, file_)) {
      std::string text(line);
      while (!text.empty() && (text.back() == '\n' || text.back() == '\r')) text.pop_back();
      if (auto at = text.find("ERROR: "); at != std::string::npos) return text.substr(at + 7);
    }
    return {};
  }

 private:
  void restore() {
    if (saved_ < 0) return;
    std::cerr.flush();
    std::fflush(stderr);
    ::dup2(saved_, STDERR_FILENO);
    ::close(saved_);
    saved_ = -1;
  }
  std::FILE* file_ = nullptr;
  int saved_ = -1;
};

std::string printable(std::string s) {
  if (s.size() > 40) s = s.substr(0, 40) + "...";
  for (char& c : s) {
    if (static_cast<unsigned char>(c) < 0x20 || static_cast<unsigned char>(c) >= 0x7f) c = '?';
  }
  return s;
}

// The `id` and `size` lines of an OctoMap header (both formats share them).
struct Header {
  std::string id;
  long long size = -1;
};

Header read_header(std::istream& in) {
  Header h;
  for (std::string line; std::getline(in, line);) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line == "data") break;
    std::istringstream words(line);
    std::string key;
    words >> key;
    if (key == "id") words >> h.id;
    if (key == "size") words >> h.size;
  }
  return h;
}

std::unique_ptr<octomap::OcTree> read_binary(const std::string& path, std::istream& in) {
  auto tree = std::make_unique<octomap::OcTree>(0.1);
  StderrCapture capture;
  if (!tree->readBinary(in)) {
    const std::string why = capture.first_error();
    fail(path, "unreadable OctoMap binary file" + (why.empty() ? std::string() : " (" + why + ")"));
  }
  return tree;
}

std::unique_ptr<octomap::OcTree> read_full(const std::string& path, std::istream& in,
                                           const Header& header) {
  if (header.id != "OcTree") {
    fail(path, "holds a " + (header.id.empty() ? std::string("tree of no type") : header.id) +
                   "; octomap_slice reads OcTree maps only");
  }
  std::unique_ptr<octomap::AbstractOcTree> any;
  {
    StderrCapture capture;
    any.reset(octomap::AbstractOcTree::read(in));
    if (!any) {
      const std::string why = capture.first_error();
      fail(path, "unreadable OctoMap file" + (why.empty() ? std::string() : " (" + why + ")"));
    }
  }
  auto* tree = dynamic_cast<octomap::OcTree*>(any.get());
  if (tree == nullptr) fail(path, "holds a " + any->getTreeType() + "; octomap_slice reads OcTree maps only");
  any.release();
  auto owned = std::unique_ptr<octomap::OcTree>(tree);
  if (header.size >= 0 && static_cast<long long>(owned->size()) != header.size) {
    fail(path, "truncated OctoMap file (read " + std::to_string(owned->size()) + " of " +
                   std::to_string(header.size) + " nodes)");
  }
  return owned;
}

}  // namespace

OctreeFile load_octree(const std::string& path) {
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) fail(path, "no such file");
  if (std::filesystem::is_directory(path, ec)) fail(path, "is a directory, not an OctoMap file");
  std::ifstream in(path, std::ios::binary);
  if (!in) fail(path, "cannot open for reading");

  std::string first;
  std::getline(in, first);
  if (!first.empty() && first.back() == '\r') first.pop_back();
  const bool binary = first.rfind(kBinaryHeader, 0) == 0;
  const bool full = !binary && first.rfind(kFullHeader, 0) == 0;
  if (!binary && !full) {
    fail(path, "not an OctoMap file (first line '" + printable(first) + "'; expected '" +
                   kBinaryHeader + "' or '" + kFullHeader + "')");
  }
  const Header header = read_header(in);
  // A .bt stores occupancy bits only, whatever tree wrote it; OctoMap would
  // read a ColorOcTree's as an OcTree without a word. Refuse it like a .ot.
  if (binary && !header.id.empty() && header.id != "OcTree")
    fail(path, "holds a " + printable(header.id) + "; octomap_slice reads OcTree maps only");
  in.clear();
  in.seekg(0);
  auto tree = binary ? read_binary(path, in) : read_full(path, in, header);
  return adopt_octree(std::move(tree), path);
}

OctreeFile adopt_octree(std::unique_ptr<octomap::OcTree> tree, std::string label) {
  if (!tree || tree->size() == 0 || tree->getRoot() == nullptr) fail(label, "the octree is empty");
  OctreeFile file;
  file.path = std::move(label);
  const unsigned depth = tree->getTreeDepth();
  file.x_keys = {1 << depth, -1};
  file.y_keys = {1 << depth, -1};
  for (auto it = tree->begin_leafs(), end = tree->end_leafs(); it != end; ++it) {
    const KeyBox b = leaf_box(it, depth);
    file.x_keys = {std::min(file.x_keys.lo, b.x.lo), std::max(file.x_keys.hi, b.x.hi)};
    file.y_keys = {std::min(file.y_keys.lo, b.y.lo), std::max(file.y_keys.hi, b.y.hi)};
  }
  file.tree = std::move(tree);
  return file;
}

}  // namespace taut::octomap_slice
