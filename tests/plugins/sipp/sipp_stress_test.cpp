// Hundreds of agents end with no conflict: the real pipeline
// (configs/default.toml: pibt8 + string_pull + sipp, loaded through the
// registry) on Berlin_1_256 and warehouse-20-40-10-2-1; the same with string
// pulling blind to critical regions (hundreds of conflicts); and a naive pull
// of our own greedy raw plan, which ignores the other agents entirely.
#include <gtest/gtest.h>

#include <chrono>
#include <fstream>
#include <sstream>

#include "taut/core/validator.hpp"
#include "taut/io/instance.hpp"
#include "taut/io/movingai.hpp"
#include "taut/runtime/pipeline.hpp"
#include "taut/runtime/registry.hpp"
#include "taut/testing/resolver_contract.hpp"

namespace {

std::vector<double> radii(const taut::Query& q) {
  std::vector<double> r;
  for (const auto& a : q.agents) r.push_back(a.radius);
  return r;
}

struct Loaded {
  taut::Registry registry;
  bool ready = false;
  Loaded() {
    registry.add_search_path(TAUT_PLUGIN_DIR);
    registry.scan();
    ready = registry.has("pibt8") && registry.has("string_pull") && registry.has("sipp");
  }
};

std::string read_text(const std::string& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

void run_pipeline(const std::string& map, const std::string& scen, int agents, bool blind) {
  Loaded plugins;
  if (!plugins.ready) GTEST_SKIP() << "pibt8, string_pull and sipp are not all built in this tree";
  std::string config = read_text("configs/default.toml");
  ASSERT_NE(config.find("critical_regions = true"), std::string::npos);
  if (blind) config.replace(config.find("critical_regions = true"), 23, "critical_regions = false");
  auto pipeline = taut::Pipeline::from_string(config, "configs/default.toml", plugins.registry);
  const taut::Grid grid = taut::read_movingai_map(map);
  const taut::Query query = taut::query_from_scenario(grid, taut::read_scenario(scen), agents, 0.35);
  const taut::PipelineResult r = pipeline.run(grid, query, taut::Deadline::in_seconds(300));
  ASSERT_TRUE(r.status.ok()) << r.status.describe();
  EXPECT_TRUE(taut::validate(grid, r.trajectories, radii(query)).ok());
  EXPECT_EQ(r.stats.at("conflicts_remaining"), 0.0);
  const double found = r.stats.at("conflicts_found");
  const double sipp = r.stats.at("resolved_by_sipp"), rev = r.stats.at("reverted");
  if (blind) {
    EXPECT_GT(found, 100.0);  // a real load
    EXPECT_GE(sipp, 0.8 * (sipp + rev)) << sipp << " by SIPP, " << rev << " reverted";
  }
  std::cout << map << ", " << agents << " agents" << (blind ? " (blind smoothing)" : "") << ": "
            << found << " conflicts found, " << sipp << " fixed by SIPP, " << rev << " reverted\n";
}

const char* kBerlin = "maps/Berlin_1_256.map";
const char* kBerlinScen = "maps/Berlin_1_256-random-20.scen";
const char* kWarehouse = "maps/warehouse-20-40-10-2-1.map";
const char* kWarehouseScen = "maps/warehouse-20-40-10-2-1-random-3.scen";

TEST(SippStress, Berlin500Agents) { run_pipeline(kBerlin, kBerlinScen, 500, false); }
TEST(SippStress, Warehouse300Agents) { run_pipeline(kWarehouse, kWarehouseScen, 300, false); }
TEST(SippStress, Berlin300AgentsBlindSmoothing) { run_pipeline(kBerlin, kBerlinScen, 300, true); }
TEST(SippStress, Warehouse300AgentsBlindSmoothing) {
  run_pipeline(kWarehouse, kWarehouseScen, 300, true);
}

TEST(SippStress, Pibt4ConfigRunsClean) {
  Loaded plugins;
  if (!plugins.ready) GTEST_SKIP() << "pibt8, string_pull and sipp are not all built in this tree";
  auto pipeline = taut::Pipeline::from_file("configs/pibt4.toml", plugins.registry);
  const taut::Grid grid = taut::read_movingai_map(kWarehouse);
  const taut::Query query =
      taut::query_from_scenario(grid, taut::read_scenario(kWarehouseScen), 200, 0.35);
  const taut::PipelineResult r = pipeline.run(grid, query, taut::Deadline::in_seconds(300));
  ASSERT_TRUE(r.status.ok()) << r.status.describe();
  EXPECT_TRUE(taut::validate(grid, r.trajectories, radii(query)).ok());
  EXPECT_EQ(r.stats.at("conflicts_remaining"), 0.0);
  // 4-connected raw moves: every raw step is axis-aligned.
  for (std::size_t k = 1; k < r.raw.configs.size(); ++k)
    for (std::size_t i = 0; i < query.size(); ++i) {
      const auto a = r.raw.configs[k - 1][i], b = r.raw.configs[k][i];
      EXPECT_TRUE(grid.x_of(a) == grid.x_of(b) || grid.y_of(a) == grid.y_of(b));
    }
}

TEST(SippStress, NaivePullOf300AgentsOnANonSquareMap) {
  const taut::testing::ResolverCase c = taut::testing::random_case(90, 60, 300, 17);
  ASSERT_FALSE(c.input.empty());
  const auto before = taut::validate(c.grid, c.input, radii(c.query));
  ASSERT_GT(before.conflicts.size(), 20u);  // a heavy load of collisions
  auto sipp = taut::testing::registry_resolver("sipp", "", TAUT_PLUGIN_DIR)();
  std::vector<taut::Trajectory> out = c.input;
  taut::Stats stats;
  const taut::Status st = sipp->resolve(c.problem(), c.raw, out, stats, taut::Deadline::in_seconds(300));
  ASSERT_TRUE(st.ok()) << st.describe();
  EXPECT_TRUE(taut::validate(c.grid, out, radii(c.query)).ok());
  EXPECT_EQ(stats.at("conflicts_remaining"), 0.0);
  std::cout << before.conflicts.size() << " conflicts: " << stats.at("resolved_by_sipp")
            << " fixed by SIPP, " << stats.at("reverted") << " reverted\n";
}

TEST(SippStress, ShortDeadlineStillEndsValid) {
  // 50 ms for hundreds of conflicts: whatever SIPP did not reach is reverted.
  const taut::testing::ResolverCase c = taut::testing::random_case(90, 60, 300, 17);
  auto sipp = taut::testing::registry_resolver("sipp", "", TAUT_PLUGIN_DIR)();
  std::vector<taut::Trajectory> out = c.input;
  taut::Stats stats;
  const auto t0 = std::chrono::steady_clock::now();
  const taut::Status st = sipp->resolve(c.problem(), c.raw, out, stats, taut::Deadline::in_seconds(0.05));
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  ASSERT_TRUE(st.ok()) << st.describe();
  EXPECT_TRUE(taut::validate(c.grid, out, radii(c.query)).ok());
  EXPECT_LT(s, 2.0);  // the deadline plus the fallback and two validations
}

}  // namespace
