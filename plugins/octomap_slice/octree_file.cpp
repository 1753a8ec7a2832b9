#include "octree_file.hpp"

#include <unistd.h>

#include <charconv>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string_view>

#include <octomap/AbstractOcTree.h>

#include "taut/core/status.hpp"
#include "taut/io/input_file.hpp"
#include "taut/io/memory_limit.hpp"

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

// What OctoMap reads before the node data. The header is tokenised the way
// OctoMap's own reader does it (`>>` on words, '#' and unknown words skip to
// the end of the line, `data` ends the header at the next newline), so the
// data starts where OctoMap will start reading it.
struct Header {
  std::string id;
  long long size = -1;  // nodes; -1 if absent
  double res = 0.0;
  std::size_t data = std::string::npos;  // offset of the node data
};

void skip_line(std::istream& in) {
  for (int c = in.get(); in.good() && c != '\n'; c = in.get()) {
  }
}

Header read_header(const std::string& path, const std::string& bytes, const std::string& format) {
  const auto bad = [&](const std::string& why) { fail(path, "unreadable OctoMap " + format + " (" + why + ")"); };
  std::istringstream in(bytes);
  std::string line;
  std::getline(in, line);  // the format line, checked by the caller
  Header h;
  for (std::string token; in >> token;) {
    if (token == "data") {
      skip_line(in);
      h.data = in.good() ? static_cast<std::size_t>(in.tellg()) : bytes.size();
      break;
    }
    if (token[0] == '#') {
      skip_line(in);
      continue;
    }
    std::string value;
    if (token == "id") {
      in >> h.id;
    } else if (token == "size") {
      if (!(in >> value)) bad("no number after 'size'");
      const auto [end, ec] = std::from_chars(value.data(), value.data() + value.size(), h.size);
      // OctoMap reads the count as a 32-bit unsigned.
      if (ec != std::errc() || end != value.data() + value.size() || h.size < 0 || h.size > UINT32_MAX)
        bad("size '" + printable(value) + "' is not a node count");
    } else if (token == "res") {
      if (!(in >> value)) bad("no number after 'res'");
      char* end = nullptr;
      h.res = std::strtod(value.c_str(), &end);
      // OctoMap keys span 2^16 voxels: 0.1 mm to 10 km voxels keep every
      // coordinate a plain float.
      if (end != value.c_str() + value.size() || !(h.res >= 1e-4 && h.res <= 1e4))
        bad("resolution '" + printable(value) + "' is not in [0.0001, 10000] m");
    } else {
      skip_line(in);
    }
  }
  if (h.data == std::string::npos) bad("the header has no 'data' line");
  if (h.res == 0.0) bad("the header has no 'res' line");
  if (h.size < 0) bad("the header has no 'size' line");
  return h;
}

// Walks the node data as OctoMap will read it, without allocating: counts the
// nodes, refuses data that ends early or nests deeper than the tree's 16
// levels (OctoMap's readers recurse unchecked and read past the end as
// garbage). Binary (.bt): two bytes per inner node, bits 2i and 2i+1 for
// child i (the low bit alone: free leaf, the high bit alone: occupied leaf,
// both: inner node, neither: no child). Full (.ot): a 4-byte value and one
// byte of child bits per node.
class NodeWalk {
 public:
  NodeWalk(std::string_view data, bool binary) : data_(data), binary_(binary) {}

  // The node count; `why` says what is wrong, empty if nothing.
  std::uint64_t count(std::string& why) {
    nodes_ = 1;
    why = walk(0);
    return nodes_;
  }

 private:
  static constexpr int kTreeDepth = 16;

  // A node with a record at `depth` (the root is at 0, the finest voxels at
  // 16): in .bt only inner nodes have one, in .ot every node.
  std::string walk(int depth) {
    if (depth > (binary_ ? kTreeDepth - 1 : kTreeDepth))
      return "nodes nest deeper than the tree's " + std::to_string(kTreeDepth) + " levels";
    const std::size_t record = binary_ ? 2 : sizeof(float) + 1;
    if (data_.size() - pos_ < record) return "the node data ends early";
    const auto* p = reinterpret_cast<const unsigned char*>(data_.data() + pos_);
    pos_ += record;
    bool inner[8] = {};
    if (binary_) {
      for (int i = 0; i < 8; ++i) {
        const unsigned code = (p[i / 4] >> (2 * (i % 4))) & 3u;
        nodes_ += code != 0;
        inner[i] = code == 3;
      }
    } else {
      for (int i = 0; i < 8; ++i) inner[i] = (p[sizeof(float)] >> i) & 1u;
      for (bool b : inner) nodes_ += b;
    }
    for (bool b : inner)
      if (b)
        if (std::string why = walk(depth + 1); !why.empty()) return why;
    return {};
  }

  std::string_view data_;
  bool binary_;
  std::size_t pos_ = 0;
  std::uint64_t nodes_ = 0;
};

// An OcTreeNode is 16 bytes (a 32-byte heap block); an inner node adds its
// 8-pointer child array (an 80-byte block).
constexpr std::uint64_t kBytesPerNode = 112;

std::unique_ptr<octomap::OcTree> read_binary(const std::string& path, std::istream& in) {
  auto tree = std::make_unique<octomap::OcTree>(0.1);
  StderrCapture capture;
  if (!tree->readBinary(in)) {
    const std::string why = capture.first_error();
    fail(path, "unreadable OctoMap binary file" + (why.empty() ? std::string() : " (" + why + ")"));
  }
  return tree;
}

std::unique_ptr<octomap::OcTree> read_full(const std::string& path, std::istream& in) {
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
  return std::unique_ptr<octomap::OcTree>(tree);
}

}  // namespace

OctreeFile load_octree(const std::string& path) {
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) fail(path, "no such file");
  if (std::filesystem::is_directory(path, ec)) fail(path, "is a directory, not an OctoMap file");
  return parse_octree(read_input_file(path, Code::InputError), path);
}

OctreeFile parse_octree(const std::string& bytes, const std::string& label) {
  const std::string_view first(bytes.data(), std::min(bytes.find('\n'), bytes.size()));
  const bool binary = first.rfind(kBinaryHeader, 0) == 0;
  const bool full = !binary && first.rfind(kFullHeader, 0) == 0;
  if (!binary && !full) {
    std::string shown(first);
    if (!shown.empty() && shown.back() == '\r') shown.pop_back();
    fail(label, "not an OctoMap file (first line '" + printable(shown) + "'; expected '" + kBinaryHeader +
                    "' or '" + kFullHeader + "')");
  }
  const std::string format = binary ? "binary file" : "file";
  const Header header = read_header(label, bytes, format);
  if (header.id != "OcTree") {
    fail(label, "holds a " + (header.id.empty() ? std::string("tree of no type") : header.id) +
                    "; octomap_slice reads OcTree maps only");
  }
  if (header.size == 0) fail(label, "the octree is empty");
  // Refused before OctoMap allocates a node: first what the header declares,
  // then what the data really holds.
  const auto declared = static_cast<std::uint64_t>(header.size);
  const auto bytes_for = [](std::uint64_t nodes) {
    return nodes > UINT64_MAX / kBytesPerNode ? UINT64_MAX : nodes * kBytesPerNode;
  };
  check_memory(label, bytes_for(declared), "an octree of " + std::to_string(declared) + " nodes");
  std::string why;
  const std::uint64_t nodes = NodeWalk(std::string_view(bytes).substr(header.data), binary).count(why);
  if (!why.empty()) fail(label, "unreadable OctoMap " + format + " (" + why + ")");
  if (nodes != declared) {
    fail(label, "unreadable OctoMap " + format + " (the header says " + std::to_string(header.size) +
                    " nodes, the data holds " + std::to_string(nodes) + ")");
  }
  std::istringstream in(bytes);
  auto tree = binary ? read_binary(label, in) : read_full(label, in);
  if (tree->size() != nodes) {
    fail(label, "unreadable OctoMap " + format + " (read " + std::to_string(tree->size()) + " of " +
                    std::to_string(nodes) + " nodes)");
  }
  return adopt_octree(std::move(tree), label);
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
