// The configuration generator contract suite (see generator_contract.hpp).
#include "taut/testing/generator_contract.hpp"

#include <chrono>

#include "taut/core/moves.hpp"
#include "taut/core/validator.hpp"
#include "taut_testing_util.hpp"

namespace taut::testing {

namespace {

struct Outcome {
  Status status;
  DiscretePlan plan;
};

Outcome run(ConfigurationGenerator& g, const Grid& grid, const Query& q, const Deadline& deadline) {
  Outcome o;
  Stats stats;
  try {
    o.status = g.generate(Problem{grid, q}, o.plan, deadline, stats);
  } catch (const std::exception& e) {
    o.status = Status::error(Code::PluginError, std::string("generate() threw: ") + e.what());
  }
  return o;
}

std::string cell_text(const Grid& g, CellId c) {
  if (c < 0 || c >= static_cast<CellId>(g.size())) return "cell #" + std::to_string(c) + " (off the map)";
  return point_text(g.x_of(c), g.y_of(c));
}

// A 13 x 6 grid cut in two by a wall at column 6; agent 1's goal is across it.
ResolverCase walled_off_case() {
  ResolverCase c;
  c.name = "walled_off_goal";
  c.grid = Grid(13, 6);
  for (int y = 0; y < 6; ++y) c.grid.set_blocked(6, y, true);
  c.query.agents = {{0, 0.35}, {1, 0.35}};
  c.query.starts = {c.grid.id(0, 0), c.grid.id(1, 4)};
  c.query.goals = {c.grid.id(4, 5), c.grid.id(11, 2)};
  return c;
}

}  // namespace

Violations plan_violations(const std::string& name, const Grid& grid, const Query& query,
                           const DiscretePlan& plan) {
  Violations v;
  const std::string at = name + ": ";
  if (plan.configs.empty()) return {at + "the plan has no configurations (configs[0] must be the starts)"};
  if (plan.configs.front() != query.starts) v.push_back(at + "configs[0] is not the query's starts");
  for (std::size_t k = 0; k < plan.configs.size(); ++k)
    if (plan.configs[k].size() != query.size()) {
      v.push_back(at + "configuration " + std::to_string(k) + " has " + std::to_string(plan.configs[k].size()) +
                  " agents, the query " + std::to_string(query.size()));
      return v;
    }
  for (std::size_t k = 1; k < plan.configs.size(); ++k)
    for (std::size_t i = 0; i < query.size(); ++i) {
      const CellId a = plan.configs[k - 1][i], b = plan.configs[k][i];
      const bool on_map = b >= 0 && b < static_cast<CellId>(grid.size()) && grid.free(b);
      if (!on_map || !adjacent_or_same(grid, a, b, 8)) {
        v.push_back(at + "agent " + std::to_string(i) + " at step " + std::to_string(k) + " goes from " +
                    cell_text(grid, a) + " to " + cell_text(grid, b) +
                    (on_map ? ": not one 8-connected move without corner cutting" : ": not a free cell"));
        return v;
      }
    }
  const ValidationReport r = validate(grid, to_trajectories(grid, plan, query.start_time), radii_of(query));
  for (const PairConflict& c : r.conflicts) {
    v.push_back(at + "agents " + std::to_string(c.a) + " and " + std::to_string(c.b) +
                " collide as disks at t " + std::to_string(c.first_contact - query.start_time) +
                " (overlap " + std::to_string(-c.min_clearance) + "): the step is not disk-safe");
    if (v.size() > 5) break;
  }
  if (plan.reached_goals && plan.configs.back() != query.goals)
    for (std::size_t i = 0; i < query.size(); ++i)
      if (plan.configs.back()[i] != query.goals[i]) {
        v.push_back(at + "the plan says every agent reached its goal, but agent " + std::to_string(i) + " ends at " +
                    cell_text(grid, plan.configs.back()[i]) + ", its goal is " + cell_text(grid, query.goals[i]));
        break;
      }
  return v;
}

std::vector<ResolverCase> generator_cases() {
  std::vector<ResolverCase> cases(3);
  cases[0].name = "random_23x14";
  random_query(23, 14, 16, 1, cases[0].grid, cases[0].query);
  cases[1].name = "random_31x12_mixed_radii";
  random_query(31, 12, 20, 11, cases[1].grid, cases[1].query, {0.2, 0.45, 0.3});
  cases[1].query.start_time = 4.0;
  ResolverCase bay = head_on_case();
  bay.name = "corridor_with_bay";
  cases[2] = bay;
  return cases;
}

Violations check_generator_reaches_goals_legally(const GeneratorFactory& make) {
  Violations v;
  for (const ResolverCase& c : generator_cases()) {
    auto g = make_or_note(make, v);
    if (!g) return v;
    const Outcome o = run(*g, c.grid, c.query, Deadline::in_seconds(60));
    if (!o.status.ok()) v.push_back(c.name + ": generate() failed on a solvable query: " + o.status.describe());
    else if (!o.plan.reached_goals) v.push_back(c.name + ": the plan stops before every agent reached its goal");
    for (std::string& s : plan_violations(c.name, c.grid, c.query, o.plan)) v.push_back(std::move(s));
  }
  return v;
}

Violations check_generator_reports_unreachable_goals(const GeneratorFactory& make) {
  Violations v;
  const ResolverCase c = walled_off_case();
  auto g = make_or_note(make, v);
  if (!g) return v;
  const Outcome o = run(*g, c.grid, c.query, Deadline::in_seconds(60));
  if (o.status.ok() && o.plan.reached_goals)
    v.push_back(c.name + ": agent 1's goal is walled off from its start, yet generate() returned ok with "
                "reached_goals = true");
  if (o.status.ok() || o.status.code == Code::NoSolution || o.status.code == Code::Timeout)
    if (!o.plan.configs.empty())
      for (std::string& s : plan_violations(c.name, c.grid, c.query, o.plan)) v.push_back(std::move(s));
  return v;
}

Violations check_generator_windows(const GeneratorFactory& make) {
  Violations v;
  const ResolverCase c = generator_cases().front();
  auto g = make_or_note(make, v);
  if (!g) return v;
  Query first = c.query;
  first.horizon = 4;
  const Outcome a = run(*g, c.grid, first, Deadline::in_seconds(60));
  if (!a.status.ok()) v.push_back(c.name + " window 1: generate() failed: " + a.status.describe());
  if (a.plan.steps() != first.horizon)
    v.push_back(c.name + " window 1: planned " + std::to_string(a.plan.steps()) + " steps, the horizon is " +
                std::to_string(first.horizon) + " (a window plans exactly its horizon)");
  for (std::string& s : plan_violations(c.name + " window 1", c.grid, first, a.plan)) v.push_back(std::move(s));
  if (!v.empty()) return v;
  Query second = c.query;
  second.starts = a.plan.configs.back();
  second.start_time = c.query.start_time + a.plan.steps();
  const Outcome b = run(*g, c.grid, second, Deadline::in_seconds(60));
  if (!b.status.ok() || !b.plan.reached_goals)
    v.push_back(c.name + " window 2 (same instance, from where window 1 ended): did not reach the goals: " +
                b.status.describe());
  for (std::string& s : plan_violations(c.name + " window 2", c.grid, second, b.plan)) v.push_back(std::move(s));
  return v;
}

Violations check_generator_keeps_held_agents(const GeneratorFactory& make) {
  Violations v;
  for (const ResolverCase& base : generator_cases()) {
    auto g = make_or_note(make, v);
    if (!g) return v;
    Query q = base.query;
    q.horizon = 6;
    q.held.assign(q.size(), 0);
    for (std::size_t i = 0; i < q.size(); i += 3) q.held[i] = 1;
    const std::string name = base.name + " window with held agents";
    const Outcome o = run(*g, base.grid, q, Deadline::in_seconds(60));
    if (!o.status.ok()) {
      v.push_back(name + ": generate() failed: " + o.status.describe());
      continue;
    }
    if (o.plan.steps() != q.horizon)
      v.push_back(name + ": planned " + std::to_string(o.plan.steps()) + " steps, the horizon is " +
                  std::to_string(q.horizon));
    bool moved = false;
    for (std::size_t i = 0; i < q.size() && !moved; ++i)
      for (std::size_t k = 0; k < o.plan.configs.size() && !moved; ++k)
        if (q.is_held(i) && i < o.plan.configs[k].size() && o.plan.configs[k][i] != q.starts[i]) {
          v.push_back(name + ": agent " + std::to_string(i) + " is held (query.held) but moves to " +
                      cell_text(base.grid, o.plan.configs[k][i]) + " at step " + std::to_string(k));
          moved = true;
        }
    for (std::string& s : plan_violations(name, base.grid, q, o.plan)) v.push_back(std::move(s));
  }
  return v;
}

Violations check_generator_expired_deadline(const GeneratorFactory& make) {
  Violations v;
  for (const ResolverCase& c : generator_cases()) {
    auto g = make_or_note(make, v);
    if (!g) return v;
    const Outcome o = run(*g, c.grid, c.query, Deadline(Deadline::Clock::now() - std::chrono::seconds(1)));
    if (!o.status.ok() && o.status.code != Code::Timeout)
      v.push_back(c.name + ": an expired deadline must give ok or Timeout, got " + o.status.describe());
    // Ok means a finished plan; Timeout may leave a partial one.
    if (o.status.ok() && !o.plan.reached_goals)
      v.push_back(c.name + ": ok with an expired deadline, but the plan stops before the goals "
                           "(return Timeout with what was planned)");
    if (!o.plan.configs.empty())
      for (std::string& s : plan_violations(c.name + " (expired deadline)", c.grid, c.query, o.plan))
        v.push_back(std::move(s));
  }
  return v;
}

Violations check_generator_deterministic(const GeneratorFactory& make) {
  Violations v;
  auto a = make_or_note(make, v), b = make_or_note(make, v);
  if (!a || !b) return v;
  for (const ResolverCase& c : generator_cases()) {
    const Outcome first = run(*a, c.grid, c.query, Deadline::in_seconds(60));
    const Outcome other = run(*b, c.grid, c.query, Deadline::in_seconds(60));
    const Outcome again = run(*a, c.grid, c.query, Deadline::in_seconds(60));
    if (other.plan.configs != first.plan.configs)
      v.push_back(c.name + ": a second instance planned differently");
    if (again.plan.configs != first.plan.configs)
      v.push_back(c.name + ": a second run of one instance planned differently");
  }
  return v;
}

bool link_GeneratorContract() { return true; }

GTEST_ALLOW_UNINSTANTIATED_PARAMETERIZED_TEST(GeneratorContract);

TEST_P(GeneratorContract, ReachesGoalsWithLegalDiskSafeMoves) {
  expect_none(check_generator_reaches_goals_legally(GetParam().make));
}
TEST_P(GeneratorContract, ReportsUnreachableGoals) {
  expect_none(check_generator_reports_unreachable_goals(GetParam().make));
}
TEST_P(GeneratorContract, KeepsTheHorizonAndContinuesAWindow) {
  expect_none(check_generator_windows(GetParam().make));
}
TEST_P(GeneratorContract, KeepsHeldAgentsInTheirStartCells) {
  expect_none(check_generator_keeps_held_agents(GetParam().make));
}
TEST_P(GeneratorContract, ExpiredDeadlineGivesTimeoutOrAFinishedPlan) {
  expect_none(check_generator_expired_deadline(GetParam().make));
}
TEST_P(GeneratorContract, SameOutputOnTwoRuns) { expect_none(check_generator_deterministic(GetParam().make)); }

}  // namespace taut::testing
