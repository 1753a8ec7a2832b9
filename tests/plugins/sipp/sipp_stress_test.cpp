// Hundreds of agents end with no conflict: the real pipeline
// (configs/default.toml: pibt8 + string_pull + sipp, loaded through the
// registry) on Berlin_1_256 and warehouse-20-40-10-2-1; the same with string
// pulling blind to critical regions (hundreds of conflicts); and a naive pull
// of our own greedy raw plan, which ignores the other agents entirely.
#include <gtest/gtest.h>

#include <algorithm>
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

// The shipped pipeline with its wall-clock budgets replaced by expansion
// budgets (max_expansions per search, total_expansions per call), so the
// result does not depend on the machine's speed.
std::string speed_independent(std::string config) {
  for (const std::string key : {"time_budget = 0.5", "total_time_budget = 10.0"}) {
    const auto at = config.find(key);
    EXPECT_NE(at, std::string::npos) << key;
    if (at != std::string::npos) config.replace(at, key.size(), key.substr(0, key.find('=')) + "= inf");
  }
  const auto resolver = config.find("[resolver]\n");
  EXPECT_NE(resolver, std::string::npos);
  if (resolver != std::string::npos) config.insert(resolver + 11, "total_expansions = 400000\n");
  return config;
}

// The same pipeline without its resolver: the smoothed trajectories SIPP got.
std::vector<taut::Trajectory> smoothed_only(const std::string& config, taut::Registry& registry,
                                            const taut::Grid& grid, const taut::Query& query) {
  std::string text = config.substr(0, config.find("[resolver]"));
  const std::string stages = "stages = [\"generator\", \"smoother\", \"resolver\"]";
  text.replace(text.find(stages), stages.size(), "stages = [\"generator\", \"smoother\"]");
  auto pipeline = taut::Pipeline::from_string(text, "configs/default.toml", registry);
  return pipeline.run(grid, query, taut::Deadline::never()).trajectories;
}

// Agents whose final trajectory is, at some time, neither their smoothed
// input nor their raw moves (a revert gives one or the other), and agents
// whose trajectory changed at all: judged from the trajectories, not from
// the resolver's own counters.
std::pair<int, int> replanned_and_changed(const std::vector<taut::Trajectory>& out,
                                          const std::vector<taut::Trajectory>& input,
                                          const std::vector<taut::Trajectory>& raw) {
  int replanned = 0, changed = 0;
  for (std::size_t i = 0; i < out.size(); ++i) {
    bool moved = false, off_both = false;
    const double end = std::max({out[i].end_time(), input[i].end_time(), raw[i].end_time()}) + 1.0;
    for (double t = 0.0; t <= end && !off_both; t += 0.125) {
      const double d_in = (out[i].at(t) - input[i].at(t)).norm();
      moved |= d_in > 1e-6;
      off_both |= d_in > 1e-6 && (out[i].at(t) - raw[i].at(t)).norm() > 1e-6;
    }
    changed += moved;
    replanned += off_both;
  }
  return {replanned, changed};
}

void run_pipeline(const std::string& map, const std::string& scen, int agents, bool blind) {
  Loaded plugins;
  if (!plugins.ready) GTEST_SKIP() << "pibt8, string_pull and sipp are not all built in this tree";
  std::string config = speed_independent(read_text("configs/default.toml"));
  ASSERT_NE(config.find("critical_regions = true"), std::string::npos);
  if (blind) config.replace(config.find("critical_regions = true"), 23, "critical_regions = false");
  auto pipeline = taut::Pipeline::from_string(config, "configs/default.toml", plugins.registry);
  const taut::Grid grid = taut::read_movingai_map(map);
  const taut::Query query = taut::query_from_scenario(grid, taut::read_scenario(scen), agents, 0.35);
  const taut::PipelineResult r = pipeline.run(grid, query, taut::Deadline::never());
  ASSERT_TRUE(r.status.ok()) << r.status.describe();
  EXPECT_TRUE(taut::validate(grid, r.trajectories, radii(query)).ok());
  // The resolver had work: the smoothed input collides.
  const std::vector<taut::Trajectory> input = smoothed_only(config, plugins.registry, grid, query);
  ASSERT_EQ(input.size(), query.size());
  const std::size_t input_conflicts = taut::validate(grid, input, radii(query)).conflicts.size();
  EXPECT_GT(input_conflicts, blind ? 100u : 0u);  // blind pulling: a real load
  const auto [replanned, changed] =
      replanned_and_changed(r.trajectories, input, taut::to_trajectories(grid, r.raw, query.start_time));
  EXPECT_GT(changed, 0);
  if (blind) EXPECT_GE(replanned, 0.8 * changed) << replanned << " replanned of " << changed << " changed";
  std::cout << map << ", " << agents << " agents" << (blind ? " (blind smoothing)" : "") << ": "
            << input_conflicts << " conflicts in the input, " << changed << " agents changed, " << replanned
            << " of them on new paths; resolver: " << r.stats.at("resolved_by_sipp") << " fixed by SIPP, "
            << r.stats.at("reverted") << " reverted\n";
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
  auto pipeline = taut::Pipeline::from_string(speed_independent(read_text("configs/pibt4.toml")),
                                              "configs/pibt4.toml", plugins.registry);
  const taut::Grid grid = taut::read_movingai_map(kWarehouse);
  const taut::Query query =
      taut::query_from_scenario(grid, taut::read_scenario(kWarehouseScen), 200, 0.35);
  const taut::PipelineResult r = pipeline.run(grid, query, taut::Deadline::never());
  ASSERT_TRUE(r.status.ok()) << r.status.describe();
  EXPECT_TRUE(taut::validate(grid, r.trajectories, radii(query)).ok());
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

TEST(SippStress, ItsOwnBudgetSpentItRevertsTheRestAndEndsValid) {
  // Ten SIPP expansions for hundreds of conflicts: what SIPP did not reach
  // goes back to raw moves, and the result is valid.
  const taut::testing::ResolverCase c = taut::testing::random_case(90, 60, 300, 17);
  auto sipp = taut::testing::registry_resolver("sipp", "total_expansions = 10", TAUT_PLUGIN_DIR)();
  std::vector<taut::Trajectory> out = c.input;
  taut::Stats stats;
  const taut::Status st = sipp->resolve(c.problem(), c.raw, out, stats, taut::Deadline::never());
  ASSERT_TRUE(st.ok()) << st.describe();
  EXPECT_TRUE(taut::validate(c.grid, out, radii(c.query)).ok());
  EXPECT_GT(stats.at("reverted"), 0.0);
  EXPECT_EQ(stats.at("conflicts_remaining"), 0.0);
}

TEST(SippStress, PastTheRunsDeadlineItStopsWithTimeout) {
  // The run's deadline is not SIPP's to overrun: an expired one (or a raised
  // cancel flag) gives Timeout, not a repair finished late.
  const taut::testing::ResolverCase c = taut::testing::random_case(90, 60, 300, 17);
  auto sipp = taut::testing::registry_resolver("sipp", "", TAUT_PLUGIN_DIR)();
  std::vector<taut::Trajectory> out = c.input;
  taut::Stats stats;
  const taut::Deadline past(taut::Deadline::Clock::now() - std::chrono::seconds(1));
  taut::Status st = sipp->resolve(c.problem(), c.raw, out, stats, past);
  EXPECT_EQ(st.code, taut::Code::Timeout) << st.describe();
  std::atomic<bool> cancel{true};
  out = c.input;
  st = sipp->resolve(c.problem(), c.raw, out, stats, taut::Deadline::in_seconds(60, &cancel));
  EXPECT_EQ(st.code, taut::Code::Cancelled) << st.describe();
}

}  // namespace
