// The exact mode through the real modules on PiBT-8 plans: random non-square
// maps, mixed radii, 4-connected raw plans, every start; every accepted change
// re-validated against all agents by brute force (debug_check), and the
// output checked again here: collision-free, starts, goals and arrival times
// kept, speeds within sqrt(2), never longer than the raw plan.
#include <gtest/gtest.h>

#include <filesystem>

#include "common/random_trajectories.hpp"
#include "taut/core/validator.hpp"
#include "taut/io/instance.hpp"
#include "taut/io/movingai.hpp"
#include "taut/plugin/configuration_generator.hpp"
#include "taut/plugin/smoother.hpp"
#include "taut/runtime/pipeline.hpp"
#include "taut/runtime/registry.hpp"

namespace {

const std::string kDir = TAUT_PLUGIN_DIR;

bool built() {
  return std::filesystem::exists(kDir + "/taut_pibt8.so") && std::filesystem::exists(kDir + "/taut_string_pull.so");
}

struct Case {
  taut::Grid grid;
  taut::Query query;
  taut::DiscretePlan raw;
};

// A PiBT-8 (or 4) plan on a random W x H map; radii alternate between
// `r_small` and `r_large`.
Case make_case(int w, int h, int agents, std::uint64_t seed, int connectivity, double r_small, double r_large) {
  taut::Registry registry;
  EXPECT_TRUE(registry.load(kDir + "/taut_pibt8.so"));
  auto gen = registry.create<taut::ConfigurationGenerator>("pibt8");
  EXPECT_TRUE(gen->configure(taut::Params::from_toml("connectivity = " + std::to_string(connectivity))).ok());
  Case c{taut::test_support::random_grid(w, h, 0.12, seed), {}, {}};
  c.query = taut::random_query(c.grid, agents, r_small, seed, connectivity);
  for (std::size_t i = 0; i < c.query.size(); ++i) c.query.agents[i].radius = i % 2 ? r_large : r_small;
  taut::Stats stats;
  EXPECT_TRUE(gen->generate({c.grid, c.query}, c.raw, taut::Deadline::never(), stats).ok());
  return c;
}

struct Result {
  taut::Status status;
  std::vector<taut::Trajectory> trajectories;
  taut::Stats stats;
};

Result run_exact(const Case& c, const std::string& extra) {
  taut::Registry registry;
  EXPECT_TRUE(registry.load(kDir + "/taut_string_pull.so"));
  auto sm = registry.create<taut::Smoother>("string_pull");
  EXPECT_TRUE(sm->configure(taut::Params::from_toml("exact = true\ndebug_check = true\n" + extra)).ok());
  Result r;
  r.trajectories = taut::to_trajectories(c.grid, c.raw, c.query.start_time);
  r.status = sm->smooth({c.grid, c.query}, c.raw, r.trajectories, r.stats, taut::Deadline::never());
  return r;
}

std::vector<double> radii_of(const taut::Query& q) {
  std::vector<double> r;
  for (const auto& a : q.agents) r.push_back(a.radius);
  return r;
}

void expect_valid_and_faithful(const Case& c, const Result& r, const std::string& what) {
  ASSERT_TRUE(r.status.ok()) << what << ": " << r.status.describe();
  const auto raw = taut::to_trajectories(c.grid, c.raw, c.query.start_time);
  ASSERT_EQ(r.trajectories.size(), raw.size());
  const taut::ValidationReport v = taut::validate(c.grid, r.trajectories, radii_of(c.query));
  EXPECT_TRUE(v.ok()) << what << ": " << v.conflicts.size() << " conflicts, " << v.obstacles.size() << " obstacle hits";
  EXPECT_EQ(r.stats.at("intersections_introduced"), 0.0) << what;
  for (std::size_t i = 0; i < raw.size(); ++i) {
    const auto& a = r.trajectories[i].waypoints;
    const auto& b = raw[i].waypoints;
    ASSERT_FALSE(a.empty());
    EXPECT_EQ(a.front().t, b.front().t) << what << " agent " << i;
    EXPECT_EQ(a.front().pos(), b.front().pos()) << what << " agent " << i;
    EXPECT_EQ(a.back().t, b.back().t) << what << " agent " << i << ": goal arrival time";
    EXPECT_EQ(a.back().pos(), b.back().pos()) << what << " agent " << i;
    EXPECT_LE(r.trajectories[i].max_speed(), std::sqrt(2.0) + 1e-9) << what << " agent " << i;
    EXPECT_LE(r.trajectories[i].length(), raw[i].length() + 1e-9) << what << " agent " << i;
  }
}

TEST(ExactPullPlan, StaysCollisionFreeOnNonSquareMapsWithMixedRadii) {
  if (!built()) GTEST_SKIP() << "pibt8 or string_pull module not built";
  double accepted = 0.0;
  for (std::uint64_t seed = 1; seed <= 6; ++seed) {
    const Case c = make_case(seed % 2 ? 23 : 12, seed % 2 ? 11 : 19, 14, seed, 8, 0.3, 0.45);
    ASSERT_TRUE(c.raw.reached_goals) << "seed " << seed;
    ASSERT_TRUE(taut::validate(c.grid, taut::to_trajectories(c.grid, c.raw), radii_of(c.query)).ok())
        << "seed " << seed << ": the raw plan must be collision-free";
    const Result r = run_exact(c, "");
    expect_valid_and_faithful(c, r, "seed " + std::to_string(seed));
    EXPECT_LT(r.stats.at("length"), r.stats.at("raw_length")) << "seed " << seed;
    accepted += r.stats.at("shortcuts_accepted");
  }
  EXPECT_GT(accepted, 20.0);
}

TEST(ExactPullPlan, SmoothsFourConnectedRawPlans) {
  if (!built()) GTEST_SKIP() << "pibt8 or string_pull module not built";
  for (std::uint64_t seed = 1; seed <= 4; ++seed) {
    const Case c = make_case(21, 13, 12, seed, 4, 0.35, 0.35);
    ASSERT_TRUE(c.raw.reached_goals) << "seed " << seed;
    const Result r = run_exact(c, "");
    expect_valid_and_faithful(c, r, "4-connected seed " + std::to_string(seed));
    // 4-connected staircases leave much to pull.
    EXPECT_GT(r.stats.at("reduction"), 0.02) << "seed " << seed;
  }
}

TEST(ExactPullPlan, EveryStartAndAblationStaysCollisionFree) {
  if (!built()) GTEST_SKIP() << "pibt8 or string_pull module not built";
  const Case c = make_case(25, 14, 24, 7, 8, 0.35, 0.35);
  ASSERT_TRUE(c.raw.reached_goals);
  for (const char* extra : {"start = \"safety_aware\"", "start = \"input\"", "retime = false",
                            "through_critical = false", "order = \"index\"", "search = \"extend\"\nlookahead = 0\nmax_passes = 1",
                            "corner_cuts = false"}) {
    const Result r = run_exact(c, extra);
    expect_valid_and_faithful(c, r, extra);
  }
}

TEST(ExactPullPlan, IsDeterministicForASeed) {
  if (!built()) GTEST_SKIP() << "pibt8 or string_pull module not built";
  const Case c = make_case(25, 14, 24, 3, 8, 0.35, 0.35);
  const Result a = run_exact(c, ""), b = run_exact(c, "");
  ASSERT_EQ(a.trajectories.size(), b.trajectories.size());
  for (std::size_t i = 0; i < a.trajectories.size(); ++i) {
    ASSERT_EQ(a.trajectories[i].waypoints.size(), b.trajectories[i].waypoints.size()) << "agent " << i;
    for (std::size_t k = 0; k < a.trajectories[i].waypoints.size(); ++k) {
      EXPECT_EQ(a.trajectories[i].waypoints[k].t, b.trajectories[i].waypoints[k].t);
      EXPECT_EQ(a.trajectories[i].waypoints[k].pos(), b.trajectories[i].waypoints[k].pos());
    }
  }
  EXPECT_EQ(a.stats.at("shortcuts_tried"), b.stats.at("shortcuts_tried"));
}

// A shipped config on random-32-32-20's first 60 agents: solved, valid, and
// smoothed with no intersection although it has no resolver.
taut::PipelineResult run_shipped(const char* config) {
  const taut::Grid grid = taut::read_movingai_map("maps/random-32-32-20.map");
  const taut::Query query = taut::query_from_scenario(grid, taut::read_scenario("maps/random-32-32-20-random-1.scen"),
                                                      60, 0.35);
  taut::Registry registry;
  registry.add_search_path(TAUT_PLUGIN_DIR);
  taut::Pipeline pipeline = taut::Pipeline::from_file(config, registry);
  taut::PipelineResult r = pipeline.run(grid, query, taut::Deadline::never());
  EXPECT_TRUE(r.solved) << config << ": " << r.status.describe();
  EXPECT_TRUE(r.validation.ok()) << config;
  if (r.solved) {
    EXPECT_EQ(r.stats.at("intersections_introduced"), 0.0) << config;
    EXPECT_GT(r.stats.at("reduction"), 0.0) << config;
    EXPECT_GE(r.stats.at("passes"), 1.0) << config;
  }
  return r;
}

TEST(ExactPullPlan, ShippedConfigNeedsNoResolver) {
  if (!built()) GTEST_SKIP() << "pibt8 or string_pull module not built";
  run_shipped("configs/exact_smooth.toml");
}

// configs/exact_smooth_refined.toml: the refiner runs its count of groups,
// and the exact smoother needs no resolver after it.
TEST(ExactPullPlan, RefinedConfigRefinesThenSmoothsWithoutAResolver) {
  if (!built()) GTEST_SKIP() << "pibt8 or string_pull module not built";
  const taut::PipelineResult r = run_shipped("configs/exact_smooth_refined.toml");
  ASSERT_TRUE(r.solved);
  EXPECT_EQ(r.stats.at("refine_iterations"), 1000.0);
  EXPECT_LE(r.stats.at("raw_sum_of_costs"), r.stats.at("first_sum_of_costs"));
}

}  // namespace
