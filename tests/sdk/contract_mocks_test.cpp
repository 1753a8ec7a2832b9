// The contracts can fail: each deliberately broken mock plugin
// (tests/fixtures/plugins/contract_mocks.cpp, lifelong_mocks.cpp) fails the
// contract it breaks,
// with a message that says what it did wrong, and passes the ones it keeps.
#include <gtest/gtest.h>

#include <string>

#include "taut/core/validator.hpp"
#include "taut/testing/assigner_contract.hpp"
#include "taut/testing/generator_contract.hpp"
#include "taut/testing/graph_source_contract.hpp"
#include "taut/testing/resolver_contract.hpp"
#include "taut/testing/smoother_contract.hpp"
#include "taut/testing/task_source_contract.hpp"

namespace taut::testing {
namespace {

template <class I>
Factory<I> mock(const std::string& type) {
  return registry_factory<I>(type, "", TAUT_MOCK_PLUGIN_DIR);
}

// True iff some violation contains `what`.
::testing::AssertionResult mentions(const Violations& v, const std::string& what) {
  for (const std::string& s : v)
    if (s.find(what) != std::string::npos) return ::testing::AssertionSuccess();
  auto r = ::testing::AssertionFailure() << v.size() << " violation(s), none mentions '" << what << "':";
  for (const std::string& s : v) r << "\n  " << s;
  return r;
}

TEST(ContractCases, RawPlansAreSafeAndInputsCollide) {
  for (const ResolverCase& c : colliding_cases()) {
    ASSERT_FALSE(c.input.empty()) << c.name;
    EXPECT_TRUE(validate(c.grid, to_trajectories(c.grid, c.raw, c.query.start_time), radii_of(c.query)).ok())
        << c.name;
    EXPECT_FALSE(validate(c.grid, c.input, radii_of(c.query)).conflicts.empty()) << c.name;
  }
  for (const ResolverCase& c : gain_cases()) ASSERT_FALSE(c.input.empty()) << c.name;
  for (const ResolverCase& c : generator_cases()) EXPECT_NE(c.grid.width(), c.grid.height()) << c.name;
}

// The gain cases are fair: each has a repair that keeps every path's shape
// and only delays one agent of the conflict (a wait at one of its waypoints).
TEST(ContractCases, GainCasesHaveALocalRepair) {
  for (const ResolverCase& c : gain_cases()) {
    const auto conflicts = validate(c.grid, c.input, radii_of(c.query)).conflicts;
    ASSERT_EQ(conflicts.size(), 1u) << c.name;
    bool repaired = false;
    for (int victim : {conflicts[0].a, conflicts[0].b})
      for (std::size_t k = 0; k + 1 < c.input[victim].waypoints.size() && !repaired; ++k)
        for (double d = 0.5; d <= 10.0 && !repaired; d += 0.5) {
          std::vector<Trajectory> t = c.input;
          auto& w = t[victim].waypoints;
          for (std::size_t j = k + 1; j < w.size(); ++j) w[j].t += d;
          w.insert(w.begin() + k + 1, Waypoint{w[k].t + d, w[k].x, w[k].y});
          repaired = validate(c.grid, t, radii_of(c.query)).ok();
        }
    EXPECT_TRUE(repaired) << c.name << ": no delay of one agent repairs it";
  }
}

TEST(ResolverContractCanFail, RevertingEverythingToRawLosesTheSmoothingGain) {
  const auto make = mock<ConflictResolver>("mock_revert_all");
  // It is safe, so the old, safety-only checks pass ...
  EXPECT_TRUE(check_resolver_repairs(make).empty());
  EXPECT_TRUE(check_resolver_keeps_conflict_free_input(make).empty());
  // ... but it changes agents in no conflict and keeps none of the gain.
  EXPECT_TRUE(mentions(check_resolver_keeps_agents_in_no_conflict(make), "was in no conflict but the resolver changed it"));
  EXPECT_TRUE(mentions(check_resolver_keeps_smoothing_gain(make), "% of the length smoothing gained"));
}

TEST(ResolverContractCanFail, MovingAGoalIsCaught) {
  const auto make = mock<ConflictResolver>("mock_goal_moving");
  EXPECT_TRUE(mentions(check_resolver_repairs(make), "moved its goal from"));
  EXPECT_TRUE(mentions(check_resolver_keeps_conflict_free_input(make), "the input has no conflict but agent"));
}

TEST(ResolverContractCanFail, ACollidingOutputIsCaught) {
  const auto make = mock<ConflictResolver>("mock_colliding_resolver");
  EXPECT_TRUE(mentions(check_resolver_repairs(make), "the output fails the validator"));
}

TEST(GeneratorContractCanFail, IgnoringOtherAgentsIsNotDiskSafe) {
  const auto make = mock<ConfigurationGenerator>("mock_selfish");
  EXPECT_TRUE(mentions(check_generator_reaches_goals_legally(make), "the step is not disk-safe"));
  EXPECT_TRUE(mentions(check_generator_reports_unreachable_goals(make), "walled off from its start"));
}

TEST(GeneratorContractCanFail, JumpingIsNotALegalMove) {
  const auto make = mock<ConfigurationGenerator>("mock_teleport");
  EXPECT_TRUE(mentions(check_generator_reaches_goals_legally(make), "not one 8-connected move"));
  EXPECT_TRUE(mentions(check_generator_windows(make), "window 1: agent"));
}

TEST(GeneratorContractCanFail, ClaimingGoalsWithoutMovingIsCaught) {
  const auto make = mock<ConfigurationGenerator>("mock_liar");
  EXPECT_TRUE(mentions(check_generator_reaches_goals_legally(make), "says every agent reached its goal"));
}

TEST(GeneratorContractCanFail, MovingAHeldAgentIsCaught) {
  const auto make = mock<ConfigurationGenerator>("mock_line");  // walks every agent to its goal
  EXPECT_TRUE(mentions(check_generator_keeps_held_agents(make), "is held (query.held) but moves"));
}

TEST(GeneratorContractCanFail, WalkingThroughWallsIsCaught) {
  const auto make = mock<ConfigurationGenerator>("mock_line");  // x then y, blind to walls
  EXPECT_TRUE(mentions(check_generator_reaches_goals_legally(make), "not a free cell"));
}

TEST(SmootherContractCanFail, ADetourLengthensThePath) {
  const auto make = mock<Smoother>("mock_detour");
  EXPECT_TRUE(mentions(check_smoother_never_lengthens(make), "must never lengthen a path"));
  EXPECT_TRUE(check_smoother_keeps_endpoints_and_arrivals(make).empty());
}

TEST(SmootherContractCanFail, MovingAStartIsCaught) {
  const auto make = mock<Smoother>("mock_bad_smoother");
  EXPECT_TRUE(mentions(check_smoother_keeps_endpoints_and_arrivals(make), "moved its start from"));
}

TEST(SmootherContractCanFail, ArrivingEarlyIsCaught) {
  const auto make = mock<Smoother>("mock_hurry");
  EXPECT_TRUE(check_smoother_never_lengthens(make).empty());
  EXPECT_TRUE(mentions(check_smoother_keeps_endpoints_and_arrivals(make), "arrival times must be kept"));
  const Violations walls = check_smoother_stays_clear_of_walls(make);
  EXPECT_TRUE(mentions(walls, "'s disk hits"));
  EXPECT_TRUE(mentions(walls, "above the top speed"));
}

TEST(GraphSourceContractCanFail, AnEmptyGridIsCaught) {
  EXPECT_TRUE(mentions(check_graph_source_builds(mock<GraphSource>("mock_empty_graph"), {}), "built a 0 x 0 grid"));
}

TEST(GraphSourceContractCanFail, ADriftingGridIsCaught) {
  const auto make = mock<GraphSource>("mock_drifting_graph");
  EXPECT_TRUE(check_graph_source_builds(make, {}).empty());
  EXPECT_TRUE(mentions(check_graph_source_deterministic(make, {}), "a second build of one instance differs"));
}

// The baseline the lifelong mocks break one rule of keeps every rule.
TAUT_TASK_SOURCE_CONTRACT_TESTS_WITH(MockGoodSource, mock<TaskSource>("mock_good_source"),
                                     "tests/fixtures/run/rooms-14x6.map", 5)
TAUT_ASSIGNER_CONTRACT_TESTS_WITH(MockNearestAssigner, mock<TaskAssigner>("mock_nearest_assigner"))

// A mock breaks one rule and keeps the others: every check but `broken` finds nothing.
using Checks = std::vector<std::pair<std::string, Violations>>;
::testing::AssertionResult keeps_all_but(const Checks& checks, const std::string& broken) {
  for (const auto& [rule, v] : checks)
    if (rule != broken && !v.empty()) return ::testing::AssertionFailure() << rule << ": " << v.front();
  return ::testing::AssertionSuccess();
}

const TaskSourceSetup kRooms{"tests/fixtures/run/rooms-14x6.map", 5};

::testing::AssertionResult keeps_the_other_source_rules(const Factory<TaskSource>& make, const std::string& broken) {
  return keeps_all_but({{"releases", check_task_source_releases(make, kRooms)},
                        {"errands", check_task_source_tasks_have_errands(make, kRooms)},
                        {"free cells", check_task_source_errands_are_free_cells(make, kRooms)},
                        {"appends", check_task_source_appends(make, kRooms)},
                        {"deterministic", check_task_source_deterministic(make, kRooms)}},
                       broken);
}

TEST(TaskSourceContractCanFail, ATaskWithoutErrandsIsCaught) {
  const auto make = mock<TaskSource>("mock_errandless_source");
  EXPECT_TRUE(mentions(check_task_source_tasks_have_errands(make, kRooms), "has no errand"));
  EXPECT_TRUE(keeps_the_other_source_rules(make, "errands"));
}

TEST(TaskSourceContractCanFail, AnErrandOnAWallIsCaught) {
  const auto make = mock<TaskSource>("mock_wall_source");
  EXPECT_TRUE(mentions(check_task_source_errands_are_free_cells(make, kRooms), "a blocked cell, not a free one"));
  EXPECT_TRUE(keeps_the_other_source_rules(make, "free cells"));
}

TEST(TaskSourceContractCanFail, OverwritingOutIsCaught) {
  const auto make = mock<TaskSource>("mock_overwriting_source");
  EXPECT_TRUE(mentions(check_task_source_appends(make, kRooms), "release() must append"));
  EXPECT_TRUE(keeps_the_other_source_rules(make, "appends"));
}

TEST(TaskSourceContractCanFail, IgnoringTheSeedIsCaught) {
  const auto make = mock<TaskSource>("mock_unseeded_source");
  EXPECT_TRUE(mentions(check_task_source_deterministic(make, kRooms), "released other errands"));
  EXPECT_TRUE(keeps_the_other_source_rules(make, "deterministic"));
}

::testing::AssertionResult keeps_the_other_assigner_rules(const Factory<TaskAssigner>& make,
                                                          const std::string& broken) {
  return keeps_all_but({{"well formed", check_assigner_well_formed(make)},
                        {"idle", check_assigner_leaves_no_agent_idle_beside_a_task(make)},
                        {"reachable", check_assigner_assigns_only_reachable_tasks(make)},
                        {"deterministic", check_assigner_deterministic(make)}},
                       broken);
}

TEST(AssignerContractCanFail, OneAgentForTwoTasksIsCaught) {
  const auto make = mock<TaskAssigner>("mock_double_booker");
  EXPECT_TRUE(mentions(check_assigner_well_formed(make), "two tasks"));
  EXPECT_TRUE(keeps_the_other_assigner_rules(make, "well formed"));
}

TEST(AssignerContractCanFail, GivingABusyAgentATaskIsCaught) {
  const auto make = mock<TaskAssigner>("mock_busy_taker");
  EXPECT_TRUE(mentions(check_assigner_well_formed(make), "which is busy"));
  EXPECT_TRUE(keeps_the_other_assigner_rules(make, "well formed"));
}

TEST(AssignerContractCanFail, LeavingAgentsIdleIsCaught) {
  const auto make = mock<TaskAssigner>("mock_lazy_assigner");
  EXPECT_TRUE(mentions(check_assigner_leaves_no_agent_idle_beside_a_task(make), "is left waiting while agent"));
  EXPECT_TRUE(keeps_the_other_assigner_rules(make, "idle"));
}

TEST(AssignerContractCanFail, AnUnreachableTaskIsCaught) {
  const auto make = mock<TaskAssigner>("mock_blind_assigner");
  EXPECT_TRUE(mentions(check_assigner_assigns_only_reachable_tasks(make), "which cannot reach it"));
  EXPECT_TRUE(keeps_the_other_assigner_rules(make, "reachable"));
}

TEST(AssignerContractCanFail, ANondeterministicAssignerIsCaught) {
  const auto make = mock<TaskAssigner>("mock_fickle_assigner");
  EXPECT_TRUE(mentions(check_assigner_deterministic(make), "a second instance given the same views assigned otherwise"));
  EXPECT_TRUE(keeps_the_other_assigner_rules(make, "deterministic"));
}

}  // namespace
}  // namespace taut::testing
