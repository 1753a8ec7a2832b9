// The real taut_string_pull.so through the registry: its descriptor, its
// parameters, the lower-bound stats against the framework's any-angle bound,
// and (when the pibt8 module is built too) the shipped pipeline configs.
#include <gtest/gtest.h>

#include <filesystem>

#include "common/random_trajectories.hpp"
#include "plan_builders.hpp"
#include "taut/core/any_angle_bound.hpp"
#include "taut/io/instance.hpp"
#include "taut/io/movingai.hpp"
#include "taut/plugin/smoother.hpp"
#include "taut/runtime/pipeline.hpp"
#include "taut/runtime/registry.hpp"

namespace {

using namespace string_pull_test;

const std::string kModule = std::string(TAUT_PLUGIN_DIR) + "/taut_string_pull.so";

std::shared_ptr<taut::Smoother> load(taut::Registry& registry, const std::string& params) {
  EXPECT_TRUE(registry.load(kModule)) << (registry.broken().empty() ? "" : registry.broken().back().reason);
  auto sm = registry.create<taut::Smoother>("string_pull");
  EXPECT_NE(sm, nullptr);
  if (sm) {
    EXPECT_TRUE(sm->configure(taut::Params::from_toml(params)).ok());
  }
  return sm;
}

TEST(StringPullPlugin, RegistersAsASmoother) {
  taut::Registry registry;
  ASSERT_TRUE(registry.load(kModule));
  const taut::PluginInfo* info = registry.find("string_pull");
  ASSERT_NE(info, nullptr);
  EXPECT_EQ(info->kind, taut::PluginKind::Smoother);
  EXPECT_FALSE(info->summary.empty());
  auto sm = registry.create<taut::Smoother>("string_pull");
  ASSERT_NE(sm, nullptr);
  try {
    (void)sm->configure(taut::Params::from_toml("region_hops = 9"));
    ADD_FAILURE() << "region_hops = 9 was accepted";
  } catch (const taut::Error& e) {
    EXPECT_EQ(e.code(), taut::Code::ConfigError);
  }
}

TEST(StringPullPlugin, NeverShorterThanTheAnyAngleLowerBound) {
  // Smoothed trajectories keep the disk off every blocked cell, so none can
  // be shorter than the point's shortest path; the stats report the bound.
  taut::Registry registry;
  auto sm = load(registry, "lower_bound = true");
  ASSERT_NE(sm, nullptr);
  for (std::uint64_t seed = 1; seed <= 8; ++seed) {
    const Grid g = taut::test_support::random_grid(17, 11, 0.15, seed);
    const DiscretePlan plan = plan_from_walks(g, taut::test_support::random_walks(g, 6, 40, seed));
    const taut::Query q = query_for(g, plan, 0.35);
    auto trajectories = taut::to_trajectories(g, plan);
    taut::Stats stats;
    ASSERT_TRUE(sm->smooth({g, q}, plan, trajectories, stats, taut::Deadline::never()).ok());
    taut::AnyAngleBound bound(g);
    double total = 0.0, length = 0.0;
    for (std::size_t i = 0; i < q.size(); ++i) {
      const double lb = bound.distance(q.starts[i], q.goals[i]);
      EXPECT_LE(lb, trajectories[i].length() + 1e-9) << "seed " << seed << " agent " << i;
      total += lb;
      length += trajectories[i].length();
    }
    EXPECT_NEAR(stats.at("lower_bound"), total, 1e-9);
    EXPECT_NEAR(stats.at("length_over_lower_bound"), length / total, 1e-12);
    EXPECT_GE(stats.at("length_over_lower_bound"), 1.0);
    EXPECT_EQ(stats.count("lower_bound_ms"), 1u);  // its time is reported
  }
}

bool pibt8_built() { return std::filesystem::exists(std::string(TAUT_PLUGIN_DIR) + "/taut_pibt8.so"); }

TEST(StringPullPlugin, ShippedConfigsRunOnARealMap) {
  if (!pibt8_built()) GTEST_SKIP() << "taut_pibt8.so is not built in this tree";
  const taut::Grid grid = taut::read_movingai_map("maps/random-32-32-20.map");
  const taut::Scenario scen = taut::read_scenario("maps/random-32-32-20-random-1.scen");
  const taut::Query query = taut::query_from_scenario(grid, scen, 40, 0.35);
  for (const char* config : {"configs/smooth.toml", "configs/naive_pull.toml"}) {
    taut::Registry registry;
    registry.add_search_path(TAUT_PLUGIN_DIR);
    taut::Pipeline pipeline = taut::Pipeline::from_file(config, registry);
    const taut::PipelineResult r = pipeline.run(grid, query, taut::Deadline::never());
    ASSERT_TRUE(r.raw.reached_goals) << config << ": " << r.status.describe();
    ASSERT_EQ(r.trajectories.size(), query.size());
    EXPECT_GT(r.stats.at("reduction"), 0.0) << config;
    // With no resolver, the plan is refused exactly when smoothing introduced
    // collisions. The smoother's count is checked against every pair tested
    // directly (no hashing, not the validator's report), and blind pulling
    // must introduce some, or the comparison would say nothing.
    int colliding = 0;
    for (std::size_t a = 0; a < r.trajectories.size(); ++a)
      for (std::size_t b = a + 1; b < r.trajectories.size(); ++b)
        colliding += taut::check_pair(r.trajectories[a], r.trajectories[b], 0.35, 0.35).has_value();
    EXPECT_EQ(double(colliding), r.stats.at("intersections_introduced")) << config;
    if (std::string(config) == "configs/naive_pull.toml") EXPECT_GT(colliding, 0) << config;
    EXPECT_EQ(r.solved, colliding == 0) << config << ": " << r.status.describe();
    EXPECT_TRUE(r.validation.obstacles.empty()) << config;
  }
}

}  // namespace
