// Two instances of one plugin type write their stats under their instance
// ids (plan file version 2); a type with one instance keeps the plain names.
#include <gtest/gtest.h>

#include "taut/runtime/pipeline.hpp"
#include "taut/runtime/registry.hpp"
#include "taut/testing/cases.hpp"

namespace taut {
namespace {

PipelineResult run_pipeline(const std::string& toml) {
  Registry registry;
  registry.add_search_path(TAUT_PLUGIN_DIR);
  registry.scan();
  Pipeline p = Pipeline::from_string(toml, "<stats test>", registry);
  Grid grid;
  Query query;
  testing::random_query(29, 17, 12, 5, grid, query);
  return p.run(grid, query, Deadline::in_seconds(60));
}

TEST(StageStats, TwoInstancesOfOneTypeDoNotCollide) {
  const PipelineResult r = run_pipeline(R"(
[pipeline]
stages = ["generator", "pull_naive", "pull_safe"]
[generator]
type = "pibt8"
[pull_naive]
type = "string_pull"
critical_regions = false
[pull_safe]
type = "string_pull"
critical_regions = true
)");
  ASSERT_TRUE(r.solved) << r.status.describe();
  ASSERT_TRUE(r.stats.count("pull_naive.raw_length"));
  ASSERT_TRUE(r.stats.count("pull_safe.raw_length"));
  EXPECT_EQ(r.stats.count("raw_length"), 0u);
  EXPECT_EQ(r.stats.count("pull_naive.critical_waypoints"), 0u);  // only with critical regions
  EXPECT_EQ(r.stats.count("pull_safe.critical_waypoints"), 1u);
  // Both pull the same raw plan.
  EXPECT_DOUBLE_EQ(r.stats.at("pull_safe.raw_length"), r.stats.at("pull_naive.raw_length"));
  EXPECT_TRUE(r.stats.count("pibt_steps"));  // one pibt8 instance: plain names
}

TEST(StageStats, OneInstanceKeepsThePlainNames) {
  const PipelineResult r = run_pipeline(R"(
[pipeline]
stages = ["generator", "smoother"]
[generator]
type = "pibt8"
[smoother]
type = "string_pull"
)");
  ASSERT_TRUE(r.solved) << r.status.describe();
  EXPECT_TRUE(r.stats.count("raw_length"));
  EXPECT_TRUE(r.stats.count("reduction"));
  EXPECT_EQ(r.stats.count("smoother.reduction"), 0u);
}

}  // namespace
}  // namespace taut
