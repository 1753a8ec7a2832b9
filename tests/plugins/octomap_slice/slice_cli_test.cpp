// `taut slice` end to end through the built command-line program.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <algorithm>
#include <cstdlib>
#include <sstream>

#include <octomap/ColorOcTree.h>

#include "octree_slicer.hpp"
#include "taut/io/map_file.hpp"
#include "taut/io/movingai.hpp"
#include "temp_dir.hpp"

namespace taut::octomap_slice {
namespace {

using testing::read_bytes;
using testing::TempDir;

const std::string kGeb079 = TAUT_SOURCE_DIR "/maps/geb079.bt";

struct CliRun {
  int code = -1;
  std::string out, err;
};

class SliceCommand : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!std::filesystem::exists(TAUT_CLI)) GTEST_SKIP() << "no " << TAUT_CLI;
  }
  CliRun taut(const std::string& args) {
    const std::string out = scratch_.file("stdout"), err = scratch_.file("stderr");
    const std::string cmd = std::string("'") + TAUT_CLI + "' " + args + " >'" + out + "' 2>'" + err + "'";
    const int status = std::system(cmd.c_str());
    return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, read_bytes(out), read_bytes(err)};
  }
  // A failing run: exit `code`, one line "taut: ..." saying `what`, no output at all.
  void expect_failure(const std::string& args, int code, const std::string& what) {
    TempDir out;
    const CliRun r = taut("slice " + args + " --out '" + out.file("x.map") + "'");
    EXPECT_EQ(r.code, code) << args << "\n" << r.err;
    EXPECT_EQ(r.err.rfind("taut: ", 0), 0u) << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    EXPECT_NE(r.err.find(what), std::string::npos) << r.err;
    EXPECT_TRUE(std::filesystem::is_empty(out.path())) << args;
  }

  TempDir scratch_;
};

struct Pgm {
  int width = 0, height = 0, maxval = 0;
  std::string pixels;
};

Pgm read_pgm(const std::string& path) {
  const std::string bytes = read_bytes(path);
  std::istringstream in(bytes);
  Pgm p;
  std::string magic;
  in >> magic >> p.width >> p.height >> p.maxval;
  EXPECT_EQ(magic, "P5");
  in.get();  // the single whitespace before the raster
  p.pixels = bytes.substr(static_cast<std::size_t>(in.tellg()));
  return p;
}

std::size_t count(const std::string& s, char c) { return static_cast<std::size_t>(std::count(s.begin(), s.end(), c)); }

TEST_F(SliceCommand, HelpListsTheFlags) {
  const CliRun r = taut("slice --help");
  EXPECT_EQ(r.code, 0);
  for (const char* flag : {"--octomap", "--z-min", "--z-max", "--resolution", "--unknown", "--inflate",
                           "--min-occupied", "--out"})
    EXPECT_NE(r.out.find(flag), std::string::npos) << flag;
}

TEST_F(SliceCommand, WritesMapFrameImageAndYaml) {
  TempDir dir;
  const CliRun r = taut("slice --octomap '" + kGeb079 + "' --z-min 0.1 --z-max 1.8 --out '" +
                     dir.file("geb079.map") + "'");
  ASSERT_EQ(r.code, 0) << r.err;
  // Exactly the four files: no temporary left behind.
  std::vector<std::string> names;
  for (const auto& e : std::filesystem::directory_iterator(dir.path())) names.push_back(e.path().filename());
  std::sort(names.begin(), names.end());
  EXPECT_EQ(names, (std::vector<std::string>{"geb079.json", "geb079.map", "geb079.pgm", "geb079.yaml"}));

  const Slice s = slice_octree(load_octree(kGeb079), SliceOptions{});
  const Grid map = read_movingai_map(dir.file("geb079.map"));
  EXPECT_EQ(map.width(), 487);
  EXPECT_EQ(map.height(), 187);
  EXPECT_EQ(map.free_count(), s.counts.free);  // unknown plans as blocked

  const Pgm pgm = read_pgm(dir.file("geb079.pgm"));
  EXPECT_EQ(pgm.width, 487);
  EXPECT_EQ(pgm.height, 187);
  EXPECT_EQ(pgm.maxval, 255);
  ASSERT_EQ(pgm.pixels.size(), 487u * 187u);
  EXPECT_EQ(count(pgm.pixels, static_cast<char>(254)), s.counts.free);
  EXPECT_EQ(count(pgm.pixels, static_cast<char>(0)), s.counts.occupied);
  EXPECT_EQ(count(pgm.pixels, static_cast<char>(205)), s.counts.unknown);
  for (int y = 0; y < map.height(); ++y)  // same orientation as the .map: row 0 on top
    for (int x = 0; x < map.width(); ++x)
      ASSERT_EQ(static_cast<unsigned char>(pgm.pixels[y * 487 + x]) == 254, map.free(x, y)) << x << "," << y;

  const std::string yaml = read_bytes(dir.file("geb079.yaml"));
  for (const char* line : {"image: geb079.pgm\n", "resolution: 0.08\n", "origin: [-8.0, -7.52, 0.0]\n",
                           "negate: 0\n", "occupied_thresh: 0.65\n", "free_thresh: 0.196\n",
                           "mode: trinary\n"})
    EXPECT_NE(yaml.find(line), std::string::npos) << line << " in\n" << yaml;

  const std::string json = read_bytes(dir.file("geb079.json"));
  for (const char* field : {"\"origin\": [\n    -8.0,\n    -7.52\n  ]", "\"resolution\": 0.08",
                            "\"width\": 487", "\"height\": 187", "\"format\": \"taut-world-frame\""})
    EXPECT_NE(json.find(field), std::string::npos) << field << " in\n" << json;
  EXPECT_NE(r.out.find("487 x 187"), std::string::npos) << r.out;
}

// The F.yaml + F.pgm pair read back (as ROS map_server reads it) is the grid
// of F.map, with the frame of F.json, for either handling of unknown cells.
TEST_F(SliceCommand, RosYamlReadsBackAsTheSameGrid) {
  for (const std::string unknown : {"blocked", "free"}) {
    TempDir dir;
    const CliRun r = taut("slice --octomap '" + kGeb079 + "' --z-min 0.1 --z-max 1.8 --unknown " + unknown +
                          " --out '" + dir.file("g.map") + "'");
    ASSERT_EQ(r.code, 0) << r.err;
    const Grid map = read_movingai_map(dir.file("g.map"));
    const Grid ros = read_map(dir.file("g.yaml"), unknown == "free" ? UnknownCells::Free : UnknownCells::Blocked);
    ASSERT_EQ(ros.width(), map.width());
    ASSERT_EQ(ros.height(), map.height());
    std::size_t unknown_cells = 0;
    for (int y = 0; y < map.height(); ++y)
      for (int x = 0; x < map.width(); ++x) {
        ASSERT_EQ(ros.blocked(x, y), map.blocked(x, y)) << unknown << " " << x << "," << y;
        unknown_cells += ros.unknown(x, y);
      }
    EXPECT_GT(unknown_cells, 0u);
    EXPECT_DOUBLE_EQ(ros.frame.resolution, 0.08);
    EXPECT_DOUBLE_EQ(ros.frame.origin_x, -8.0);
    EXPECT_DOUBLE_EQ(ros.frame.origin_y, -7.52);
  }
}

TEST_F(SliceCommand, OptionsReachThePlugin) {
  TempDir dir;
  const CliRun r = taut("slice --octomap '" + kGeb079 +
                     "' --z-min 0.1 --z-max 1.8 --resolution 0.16 --unknown free --inflate 0.16 "
                     "--min-occupied 2 --out '" + dir.file("coarse.map") + "'");
  ASSERT_EQ(r.code, 0) << r.err;
  SliceOptions o;
  o.cell_voxels = 2;
  o.unknown = UnknownPolicy::Free;
  o.inflate = 0.16;
  o.min_occupied = 2;
  const Slice s = slice_octree(load_octree(kGeb079), o);
  const Grid map = read_movingai_map(dir.file("coarse.map"));
  EXPECT_EQ(map.width(), 244);
  EXPECT_EQ(map.height(), 94);
  EXPECT_EQ(map.free_count(), s.grid.free_count());
  const Pgm pgm = read_pgm(dir.file("coarse.pgm"));
  EXPECT_EQ(count(pgm.pixels, static_cast<char>(254)) + count(pgm.pixels, static_cast<char>(205)),
            map.free_count());
  EXPECT_NE(read_bytes(dir.file("coarse.yaml")).find("resolution: 0.16\n"), std::string::npos);
}

TEST_F(SliceCommand, BadInputWritesNothing) {
  TempDir in;
  const std::string text = in.write("notes.bt", "not an octree\n");
  octomap::ColorOcTree colour(0.1);
  colour.updateNode(octomap::point3d(0.05f, 0.05f, 0.5f), true);
  ASSERT_TRUE(colour.write(in.file("colour.ot")));
  octomap::OcTree empty(0.1);
  ASSERT_TRUE(empty.writeBinary(in.file("empty.bt")));
  const std::string band = " --z-min 0.1 --z-max 1.8";
  expect_failure("--octomap '" + in.file("missing.bt") + "'" + band, 30, "no such file");
  expect_failure("--octomap '" + text + "'" + band, 30, "not an OctoMap file");
  expect_failure("--octomap '" + in.file("colour.ot") + "'" + band, 30, "ColorOcTree");
  expect_failure("--octomap '" + in.file("empty.bt") + "'" + band, 30, "empty");
  octomap::ColorOcTree colour_bt(0.1);
  colour_bt.updateNode(octomap::point3d(0.05f, 0.05f, 0.5f), true);
  ASSERT_TRUE(colour_bt.writeBinary(in.file("colour.bt")));
  expect_failure("--octomap '" + in.file("colour.bt") + "'" + band, 30,
                 "holds a ColorOcTree; octomap_slice reads OcTree maps only");
  expect_failure("--octomap '" + kGeb079 + "'" + band + " --unknown maybe", 33, "--unknown");
  expect_failure("--octomap '" + kGeb079 + "' --z-min 0.1", 33, "--z-max");
}

// Every mistake in the flags is a usage error (33) in one short line,
// whether the command line or the plugin notices it.
TEST_F(SliceCommand, FlagMistakesAreUsageErrorsInOneShortLine) {
  const std::string file = "--octomap '" + kGeb079 + "'";
  const std::string band = " --z-min 0.1 --z-max 1.8";
  const std::pair<std::string, std::string> cases[] = {
      {file + " --z-min 1.8 --z-max 0.1", "--z-min (1.8) must be below --z-max (0.1)"},
      {file + " --z-min 1 --z-max 1", "--z-min (1.0) must be below --z-max (1.0)"},
      {file + band + " --resolution 0", "--resolution must be a positive number of metres"},
      {file + band + " --resolution -0.16", "--resolution must be a positive number of metres"},
      {file + band + " --inflate -1", "--inflate must be zero or a positive number of metres"},
      {file + band + " --min-occupied 0", "--min-occupied must be a positive number of voxels"},
      {file + band + " --resolution 0.1", "--resolution"},  // not a multiple of 0.08
  };
  for (const auto& [args, what] : cases) {
    expect_failure(args, 33, what);
    const CliRun r = taut("slice " + args + " --out '" + scratch_.file("x.map") + "'");
    EXPECT_LT(r.err.size(), 160u) << r.err;
  }
}

TEST_F(SliceCommand, AnInflationThatLeavesNoFreeCellIsRefused) {
  // Bounded (it returns), but a map with no free cell is refused: exit 30,
  // one line naming the inflation, nothing written.
  expect_failure("--octomap '" + kGeb079 + "' --z-min 0.1 --z-max 1.8 --inflate 1e6", 30,
                 "no free cell in the band [0.1, 1.8) m after inflating by 1000000 m");
}

// Old F.map, F.json and F.pgm, and a folder named F.yaml: the slice cannot
// write F.yaml, so it writes nothing and every old file stays as it was.
TEST_F(SliceCommand, AFailedWriteKeepsEveryOldOutputFile) {
  TempDir out;
  const std::vector<std::string> files = {"f.map", "f.json", "f.pgm"};
  for (const std::string& f : files) out.write(f, "old " + f);
  std::filesystem::create_directories(out.path() / "f.yaml");
  const CliRun r = taut("slice --octomap '" + kGeb079 + "' --z-min 0.1 --z-max 1.8 --out '" +
                        out.file("f.map") + "'");
  EXPECT_EQ(r.code, 30) << r.err;
  EXPECT_NE(r.err.find("f.yaml: cannot write: is a directory"), std::string::npos) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  for (const std::string& f : files) EXPECT_EQ(read_bytes(out.file(f)), "old " + f) << f;
  EXPECT_TRUE(std::filesystem::is_directory(out.path() / "f.yaml"));
  std::size_t entries = 0;
  for (const auto& e : std::filesystem::directory_iterator(out.path())) entries += e.exists();
  EXPECT_EQ(entries, 4u);  // no temporary file left behind
}

}  // namespace
}  // namespace taut::octomap_slice
