// The real plugin module, loaded through taut::Registry: parameters, errors
// and the pipeline's graph stage.
#include <gtest/gtest.h>

#include <octomap/ColorOcTree.h>

#include "octree_slicer.hpp"
#include "synthetic_room.hpp"
#include "taut/core/status.hpp"
#include "taut/plugin/graph_source.hpp"
#include "taut/runtime/pipeline.hpp"
#include "taut/runtime/registry.hpp"
#include "temp_dir.hpp"

namespace taut::octomap_slice {
namespace {

using testing::Room;
using testing::TempDir;

const std::string kGeb079 = TAUT_SOURCE_DIR "/maps/geb079.bt";

class OctomapSlicePlugin : public ::testing::Test {
 protected:
  void SetUp() override {
    registry_.add_search_path(TAUT_PLUGIN_DIR);
    registry_.scan();
    ASSERT_TRUE(registry_.has("octomap_slice"));
  }
  std::shared_ptr<GraphSource> configured(const std::string& toml) {
    auto source = registry_.create<GraphSource>("octomap_slice");
    EXPECT_NE(source, nullptr);
    params_ = Params::from_toml(toml, "test.toml");
    const Status st = source->configure(params_);
    EXPECT_TRUE(st.ok()) << st.message;
    return source;
  }
  // configure() must refuse `toml` with a ConfigError naming `key`.
  void expect_config_error(const std::string& toml, const std::string& key) {
    auto source = registry_.create<GraphSource>("octomap_slice");
    try {
      const Status st = source->configure(Params::from_toml(toml, "test.toml"));
      ADD_FAILURE() << "accepted: " << toml << " (" << st.message << ")";
    } catch (const Error& e) {
      EXPECT_EQ(e.code(), Code::ConfigError) << e.what();
      EXPECT_NE(std::string(e.what()).find(key), std::string::npos) << e.what();
      EXPECT_EQ(std::string(e.what()).find('\n'), std::string::npos) << e.what();
    }
  }
  Status build(const std::string& toml, Grid& grid, const std::string& map_path = "") {
    return configured(toml)->build({map_path}, grid, Deadline::never());
  }

  Registry registry_;
  Params params_;
};

TEST_F(OctomapSlicePlugin, RegistersAsAGraphSource) {
  const PluginInfo* info = registry_.find("octomap_slice");
  ASSERT_NE(info, nullptr);
  EXPECT_EQ(info->kind, PluginKind::Graph);
  EXPECT_NE(info->file.find("taut_octomap_slice"), std::string::npos);
}

TEST_F(OctomapSlicePlugin, SlicesGeb079LikeTheLibrary) {
  Grid grid;
  const Status st = build("file = \"" + kGeb079 + "\"\nz_min = 0.1\nz_max = 1.8\n", grid);
  ASSERT_TRUE(st.ok()) << st.message;
  EXPECT_EQ(grid.width(), 487);
  EXPECT_EQ(grid.height(), 187);
  EXPECT_DOUBLE_EQ(grid.frame.resolution, 0.08);
  EXPECT_DOUBLE_EQ(grid.frame.origin_x, -8.0);
  EXPECT_DOUBLE_EQ(grid.frame.origin_y, -7.52);
  const Slice s = slice_octree(load_octree(kGeb079), SliceOptions{});
  EXPECT_EQ(grid.free_count(), s.counts.free);
  EXPECT_TRUE(grid.has_unknown());
  for (CellId c = 0; c < static_cast<CellId>(grid.size()); ++c) {
    ASSERT_EQ(grid.free(c), s.grid.free(c)) << c;
  }
  EXPECT_TRUE(params_.unread_keys().empty());
}

TEST_F(OctomapSlicePlugin, RelativeFileIsReadFromTheCurrentFolder) {
  const auto cwd = std::filesystem::current_path();
  std::filesystem::current_path(TAUT_SOURCE_DIR);
  Grid grid;
  const Status st = build("file = \"maps/geb079.bt\"\n", grid);
  std::filesystem::current_path(cwd);
  ASSERT_TRUE(st.ok()) << st.message;
  EXPECT_EQ(grid.width(), 487);
}

TEST_F(OctomapSlicePlugin, MapPathIsUsedWithoutFile) {
  TempDir dir;
  ASSERT_TRUE(Room::build()->writeBinary(dir.file("room.bt")));
  Grid grid;
  const Status st = build("z_min = 0.1\nz_max = 1.8\n", grid, dir.file("room.bt"));
  ASSERT_TRUE(st.ok()) << st.message;
  EXPECT_EQ(grid.width(), 20);
  EXPECT_EQ(grid.height(), 12);
  EXPECT_EQ(grid.size() - grid.free_count(), 88u + 9u);
}

TEST_F(OctomapSlicePlugin, AnInflationThatLeavesNoFreeCellIsAnInputError) {
  TempDir dir;
  ASSERT_TRUE(Room::build()->writeBinary(dir.file("room.bt")));
  Grid grid;
  ASSERT_TRUE(build("z_min = 0.1\nz_max = 1.8\ninflate = 0.2\n", grid, dir.file("room.bt")).ok());
  EXPECT_GT(grid.free_count(), 0u);
  Grid none;
  const Status st = build("z_min = 0.1\nz_max = 1.8\ninflate = 5.0\n", none, dir.file("room.bt"));
  EXPECT_EQ(st.code, Code::InputError) << st.message;
  EXPECT_NE(st.message.find("no free cell"), std::string::npos) << st.message;
  EXPECT_NE(st.message.find("after inflating by 5 m"), std::string::npos) << st.message;
  EXPECT_EQ(none.size(), 0u);  // the caller's grid is left as it was
}

TEST_F(OctomapSlicePlugin, EveryParameterIsRead) {
  TempDir dir;
  ASSERT_TRUE(Room::build()->writeBinary(dir.file("room.bt")));
  Grid grid;
  const Status st = build("file = \"" + dir.file("room.bt") +
                              "\"\nz_min = 0.1\nz_max = 1.8\nresolution = 0.1\nunknown = \"free\"\n"
                              "inflate = 0.1\nmin_occupied = 2\nmin_x = -0.6\nmax_x = 0.2\n"
                              "min_y = 0.5\nmax_y = 1.0\n",
                          grid);
  ASSERT_TRUE(st.ok()) << st.message;
  EXPECT_TRUE(params_.unread_keys().empty());
  // min_occupied = 2 drops the table (one voxel thick): nothing left to block.
  EXPECT_EQ(grid.width(), 8);
  EXPECT_EQ(grid.free_count(), 40u);
}

TEST_F(OctomapSlicePlugin, TyposAreLeftUnread) {
  configured("file = \"x.bt\"\nz_mni = 0.2\n");
  EXPECT_EQ(params_.unread_keys(), std::vector<std::string>{"z_mni"});
}

TEST_F(OctomapSlicePlugin, CoarserResolution) {
  Grid grid;
  ASSERT_TRUE(build("file = \"" + kGeb079 + "\"\nresolution = 0.16\n", grid).ok());
  EXPECT_EQ(grid.width(), 244);
  EXPECT_EQ(grid.height(), 94);
  EXPECT_DOUBLE_EQ(grid.frame.resolution, 0.16);
}

TEST_F(OctomapSlicePlugin, ResolutionThatIsNotAMultipleIsRefused) {
  Grid grid;
  const Status st = build("file = \"" + kGeb079 + "\"\nresolution = 0.1\n", grid);
  EXPECT_EQ(st.code, Code::ConfigError);
  EXPECT_NE(st.message.find("test.toml:2:"), std::string::npos) << st.message;
  EXPECT_NE(st.message.find("resolution"), std::string::npos) << st.message;
  EXPECT_NE(st.message.find("0.08"), std::string::npos) << st.message;
}

TEST_F(OctomapSlicePlugin, BadParametersAreRefused) {
  expect_config_error("z_min = 1.8\nz_max = 0.1\n", "z_max");
  expect_config_error("z_min = 0.5\nz_max = 0.5\n", "z_max");
  expect_config_error("z_min = 2.0\n", "z_min");  // above the default z_max
  expect_config_error("z_min = \"low\"\n", "z_min");
  expect_config_error("unknown = \"maybe\"\n", "unknown");
  expect_config_error("inflate = -0.1\n", "inflate");
  expect_config_error("min_occupied = 0\n", "min_occupied");
  expect_config_error("resolution = -0.08\n", "resolution");
  expect_config_error("min_x = 3.0\nmax_x = 1.0\n", "max_x");
  expect_config_error("min_y = 1.0\nmax_y = 1.0\n", "max_y");
}

TEST_F(OctomapSlicePlugin, BadFilesAreInputErrors) {
  TempDir dir;
  octomap::ColorOcTree colour(0.1);
  colour.updateNode(octomap::point3d(0.05f, 0.05f, 0.5f), true);
  ASSERT_TRUE(colour.write(dir.file("colour.ot")));
  octomap::OcTree empty(0.1);
  ASSERT_TRUE(empty.writeBinary(dir.file("empty.bt")));
  const std::string text = dir.write("notes.bt", "hello\n");
  const std::pair<std::string, std::string> cases[] = {
      {dir.file("missing.bt"), "no such file"},
      {text, "not an OctoMap file"},
      {dir.file("empty.bt"), "the octree is empty"},
      {dir.file("colour.ot"), "ColorOcTree"},
  };
  for (const auto& [path, what] : cases) {
    Grid grid;
    const Status st = build("file = \"" + path + "\"\n", grid);
    EXPECT_EQ(st.code, Code::InputError) << path;
    EXPECT_NE(st.message.find(path), std::string::npos) << st.message;
    EXPECT_NE(st.message.find(what), std::string::npos) << st.message;
  }
  Grid grid;
  EXPECT_EQ(build("", grid).code, Code::InputError);  // neither `file` nor a map path
}

TEST_F(OctomapSlicePlugin, GraphStageOfTheOctomapPipeline) {
  if (!registry_.has("pibt8")) GTEST_SKIP() << "pibt8 is not built in this tree";
  // From another folder: the config's `file` is relative to the config.
  const auto cwd = std::filesystem::current_path();
  TempDir elsewhere;
  std::filesystem::current_path(elsewhere.path());
  ASSERT_FALSE(std::filesystem::exists("maps/geb079.bt"));
  Grid grid;
  try {
    Pipeline pipeline = Pipeline::from_file(TAUT_SOURCE_DIR "/configs/octomap.toml", registry_);
    EXPECT_TRUE(pipeline.has_graph_stage());
    grid = pipeline.build_graph({}, Deadline::never());
  } catch (const Error& e) {
    ADD_FAILURE() << e.what();
  }
  std::filesystem::current_path(cwd);
  EXPECT_EQ(grid.width(), 487);
  EXPECT_EQ(grid.height(), 187);
  EXPECT_DOUBLE_EQ(grid.frame.resolution, 0.08);
}

}  // namespace
}  // namespace taut::octomap_slice
