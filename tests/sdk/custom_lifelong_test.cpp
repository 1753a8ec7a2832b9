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

}  // namespace
