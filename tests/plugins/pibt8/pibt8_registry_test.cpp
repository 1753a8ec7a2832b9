// The built module, loaded through the registry like the pipeline does.
#include <gtest/gtest.h>

#include "pibt8_test_util.hpp"
#include "taut/io/instance.hpp"
#include "taut/plugin/configuration_generator.hpp"
#include "taut/runtime/registry.hpp"

namespace {

using namespace pibt8_test;

TEST(Pibt8Module, LoadsThroughTheRegistryAndPlans) {
  taut::Registry registry;
  registry.add_search_path(TAUT_PLUGIN_DIR);
  registry.scan();
  ASSERT_TRUE(registry.has("pibt8"));
  bool listed = false;
  for (const taut::PluginInfo& info : registry.plugins())
    if (info.type == "pibt8") {
      listed = true;
      EXPECT_EQ(info.kind, taut::PluginKind::Generator);
      EXPECT_NE(info.file.find("taut_pibt8.so"), std::string::npos);
    }
  EXPECT_TRUE(listed);

  auto gen = registry.create<taut::ConfigurationGenerator>("pibt8");
  ASSERT_TRUE(gen);
  ASSERT_TRUE(gen->configure(taut::Params::from_toml("connectivity = 4\nseed = 3")).ok());
  const taut::Grid grid = taut::read_movingai_map(map_path("random-32-32-20.map"));
  const taut::Query query = taut::random_query(grid, 60, 0.45, 4, 4);
  taut::DiscretePlan plan;
  taut::Stats stats;
  const taut::Status st = gen->generate({grid, query}, plan, taut::Deadline::never(), stats);
  ASSERT_TRUE(st.ok()) << st.describe();
  expect_valid_plan(grid, query, plan, 4);
  EXPECT_EQ(stats.at("distance_tables"), 60);
  EXPECT_GT(stats.at("pibt_steps"), 0);
}

TEST(Pibt8Module, TableThreadsDoNotChangeThePlan) {
  taut::Registry registry;
  registry.add_search_path(TAUT_PLUGIN_DIR);
  registry.scan();
  const taut::Grid grid = taut::read_movingai_map(map_path("warehouse-20-40-10-2-1.map"));
  const taut::Query query = taut::random_query(grid, 120, 0.35, 9, 8);
  std::vector<taut::DiscretePlan> plans;
  for (const char* threads : {"table_threads = 1", "table_threads = 2", "table_threads = 3"}) {
    auto gen = registry.create<taut::ConfigurationGenerator>("pibt8");
    ASSERT_TRUE(gen->configure(taut::Params::from_toml(threads)).ok());
    taut::DiscretePlan plan;
    taut::Stats stats;
    ASSERT_TRUE(gen->generate({grid, query}, plan, taut::Deadline::never(), stats).ok());
    EXPECT_EQ(stats.at("distance_tables"), 120) << threads;
    plans.push_back(std::move(plan));
  }
  EXPECT_EQ(plans[0].configs, plans[1].configs);
  EXPECT_EQ(plans[0].configs, plans[2].configs);
}

TEST(Pibt8Module, BadParameterThroughTheModuleIsAConfigError) {
  taut::Registry registry;
  registry.add_search_path(TAUT_PLUGIN_DIR);
  registry.scan();
  auto gen = registry.create<taut::ConfigurationGenerator>("pibt8");
  ASSERT_TRUE(gen);
  try {
    gen->configure(taut::Params::from_toml("connectivity = 6"));
    ADD_FAILURE() << "connectivity = 6 was accepted";
  } catch (const taut::Error& e) {
    EXPECT_EQ(e.code(), taut::Code::ConfigError);
    EXPECT_NE(std::string(e.what()).find("connectivity"), std::string::npos) << e.what();
  }
}

}  // namespace
