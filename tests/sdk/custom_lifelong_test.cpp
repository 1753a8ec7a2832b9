// A user's own task source and assigner, loaded from their folder by name in
// the lifelong config, serve a map through `taut run` without touching the
// framework: tasks get finished and the executed run validates.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "common/cli_run.hpp"

namespace {

using taut::test_support::run_taut;

TEST(CustomLifelongPlugins, ServeAMapThroughTautRun) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "taut_custom_lifelong_test";
  std::filesystem::create_directories(dir);
  const std::string out = (dir / "run.json").string(), csv = (dir / "steps.csv").string();
  const std::string map = "tests/fixtures/run/rooms-14x6.map";
  const auto r = run_taut("run --config tests/sdk/custom_lifelong.toml --map " + map +
                          " --agents 4 --steps 60 --quiet --plugin-path " + TAUT_MOCK_PLUGIN_DIR + " --out " + out +
                          " --csv " + csv);
  ASSERT_EQ(r.code, 0) << r.output;
  std::ifstream in(csv);
  std::string line;
  std::getline(in, line);  // header: step,tasks_finished,...
  int finished = 0, rows = 0;
  while (std::getline(in, line)) {
    std::istringstream row(line);
    std::string step, tasks;
    std::getline(row, step, ',');
    std::getline(row, tasks, ',');
    finished += std::stoi(tasks);
    ++rows;
  }
  EXPECT_EQ(rows, 60);
  EXPECT_GT(finished, 0) << "the custom source's tasks were never finished";
  const auto v = run_taut("validate " + out + " --map " + map);
  EXPECT_EQ(v.code, 0) << v.output;
  std::filesystem::remove_all(dir);
}

// taut plugins --check names the lifelong kinds too.
TEST(CustomLifelongPlugins, ModuleCheckNamesTheirKinds) {
  for (const auto& [module, kind] : {std::pair{"taut_mock_good_source.so", "task source"},
                                     std::pair{"taut_mock_nearest_assigner.so", "task assigner"}}) {
    const auto r = run_taut(std::string("plugins --check ") + TAUT_MOCK_PLUGIN_DIR + "/" + module);
    EXPECT_EQ(r.code, 0) << r.output;
    EXPECT_NE(r.output.find(std::string("kind:        ") + kind + "\n"), std::string::npos) << r.output;
  }
}

// The example's lifelong config names its modules, and no plugin folder that
// a clean clone lacks: without the modules' folder the run stops at the
// missing plugin (exit 32), after the config was read.
TEST(CustomLifelongPlugins, TheExampleConfigNamesItsModules) {
  const auto r = run_taut("run --config examples/lifelong_plugins/lifelong.toml --map tests/fixtures/run/rooms-14x6.map"
                          " --agents 3 --steps 5 --quiet");
  EXPECT_EQ(r.code, 32) << r.output;
  EXPECT_NE(r.output.find("every_source"), std::string::npos) << r.output;
}

}  // namespace
