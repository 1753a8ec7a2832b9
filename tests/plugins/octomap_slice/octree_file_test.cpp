// Reading .bt and .ot files, and refusing everything that is not an OcTree.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <thread>

#include <octomap/ColorOcTree.h>
#include <octomap/OcTreeStamped.h>

#include "common/fifo_writer.hpp"
#include "octree_file.hpp"
#include "octree_slicer.hpp"
#include "synthetic_room.hpp"
#include "taut/core/status.hpp"
#include "temp_dir.hpp"

namespace taut::octomap_slice {
namespace {

using testing::read_bytes;
using testing::Room;
using testing::TempDir;

// Loading `path` fails with one line of InputError that names the file and says `what`.
void expect_refused(const std::string& path, const std::string& what) {
  try {
    load_octree(path);
    ADD_FAILURE() << path << " loaded";
  } catch (const Error& e) {
    const std::string message = e.what();
    EXPECT_EQ(e.code(), Code::InputError) << message;
    EXPECT_EQ(message.rfind(path + ": ", 0), 0u) << message;
    EXPECT_NE(message.find(what), std::string::npos) << message;
    EXPECT_EQ(message.find('\n'), std::string::npos) << message;
  }
}

void expect_room_counts(const OctreeFile& f) {
  const Slice s = slice_octree(f, SliceOptions{});
  EXPECT_EQ(s.counts.occupied, 88u);
  EXPECT_EQ(s.counts.unknown, 9u);
  EXPECT_EQ(s.counts.free, 143u);
  EXPECT_NEAR(s.grid.frame.origin_x, -0.8, 1e-12);
}

TEST(OctomapSliceFile, ReadsFullOtFiles) {
  TempDir dir;
  ASSERT_TRUE(Room::build()->write(dir.file("room.ot")));
  const OctreeFile f = load_octree(dir.file("room.ot"));
  EXPECT_EQ(f.tree->getTreeType(), "OcTree");
  EXPECT_DOUBLE_EQ(f.tree->getResolution(), 0.1);
  expect_room_counts(f);
}

TEST(OctomapSliceFile, ReadsBinaryBtFiles) {
  TempDir dir;
  ASSERT_TRUE(Room::build()->writeBinary(dir.file("room.bt")));
  expect_room_counts(load_octree(dir.file("room.bt")));
}

TEST(OctomapSliceFile, FormatComesFromTheContentNotTheExtension) {
  TempDir dir;
  ASSERT_TRUE(Room::build()->write(dir.file("room.ot")));
  std::filesystem::rename(dir.file("room.ot"), dir.file("misnamed.bt"));
  expect_room_counts(load_octree(dir.file("misnamed.bt")));
}

TEST(OctomapSliceFile, MissingFile) { expect_refused("maps/no-such-map.bt", "no such file"); }

TEST(OctomapSliceFile, DevicesAndFifosAreRefusedWithoutReading) {
  expect_refused("/dev/null", "not a regular file (a character device)");
  TempDir dir;
  const test_support::FifoWriter fifo(dir.file("room.bt"));
  expect_refused(fifo.path(), "not a regular file (a FIFO)");
}

TEST(OctomapSliceFile, TextFileIsNotAnOctomap) {
  TempDir dir;
  expect_refused(dir.write("notes.bt", "type octile\nheight 4\n"), "not an OctoMap file");
  expect_refused(dir.write("empty.ot", ""), "not an OctoMap file");
  expect_refused(dir.path().string(), "directory");
}

TEST(OctomapSliceFile, EmptyTreesAreRefused) {
  TempDir dir;
  octomap::OcTree empty(0.1);
  ASSERT_TRUE(empty.writeBinary(dir.file("empty.bt")));
  ASSERT_TRUE(empty.write(dir.file("empty.ot")));
  expect_refused(dir.file("empty.bt"), "the octree is empty");
  expect_refused(dir.file("empty.ot"), "the octree is empty");
}

TEST(OctomapSliceFile, ColourAndOtherTreeTypesAreRefused) {
  TempDir dir;
  octomap::ColorOcTree colour(0.1);
  colour.updateNode(octomap::point3d(0.05f, 0.05f, 0.5f), true);
  ASSERT_TRUE(colour.write(dir.file("colour.ot")));
  expect_refused(dir.file("colour.ot"), "holds a ColorOcTree; octomap_slice reads OcTree maps only");
  octomap::OcTreeStamped stamped(0.1);
  stamped.updateNode(octomap::point3d(0.05f, 0.05f, 0.5f), true);
  ASSERT_TRUE(stamped.write(dir.file("stamped.ot")));
  expect_refused(dir.file("stamped.ot"), "holds a OcTreeStamped");
}

TEST(OctomapSliceFile, TruncatedFilesAreRefused) {
  TempDir dir;
  const std::string bt = read_bytes(TAUT_SOURCE_DIR "/maps/geb079.bt");
  expect_refused(dir.write("half.bt", bt.substr(0, bt.size() / 2)), "unreadable OctoMap binary file");
  expect_refused(dir.write("header.bt", bt.substr(0, 40)), "unreadable OctoMap binary file");
  ASSERT_TRUE(Room::build()->write(dir.file("room.ot")));
  const std::string ot = read_bytes(dir.file("room.ot"));
  expect_refused(dir.write("half.ot", ot.substr(0, ot.size() / 2)), "OctoMap file");
}

}  // namespace
}  // namespace taut::octomap_slice
