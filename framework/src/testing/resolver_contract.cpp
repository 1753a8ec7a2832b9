// The resolver contract suite (see resolver_contract.hpp); its problems are
// built in resolver_cases.cpp.
#include "taut/testing/resolver_contract.hpp"

#include <atomic>
#include <chrono>
#include <cmath>
#include <sstream>

#include "taut/core/validator.hpp"
#include "taut_testing_util.hpp"

namespace taut::testing {

namespace {

struct Outcome {
  Status status;
  std::vector<Trajectory> out;
  Stats stats;
};

Outcome run(ConflictResolver& r, const ResolverCase& c, const Deadline& deadline) {
  Outcome o;
  o.out = c.input;
  try {
    o.status = r.resolve(c.problem(), c.raw, o.out, o.stats, deadline);
  } catch (const std::exception& e) {
    o.status = Status::error(Code::PluginError, std::string("resolve() threw: ") + e.what());
  }
  return o;
}

// The output is valid and keeps every start, start time and goal.
void check_valid(const ResolverCase& c, const Outcome& o, Violations& v) {
  const std::string at = c.name + ": ";
  if (o.out.size() != c.input.size()) {
    v.push_back(at + "returned " + std::to_string(o.out.size()) + " trajectories for " +
                std::to_string(c.input.size()) + " agents");
    return;
  }
  const ValidationReport rep = validate(c.grid, o.out, radii_of(c.query));
  if (!rep.ok()) v.push_back(at + "the output fails the validator: " + describe_report(rep));
  for (std::size_t i = 0; i < o.out.size(); ++i) check_endpoints(at, i, c.input[i], o.out[i], false, v);
  if (auto it = o.stats.find("conflicts_remaining"); it != o.stats.end() && it->second != 0.0)
    v.push_back(at + "stats say conflicts_remaining = " + std::to_string(it->second));
}

ResolverCase far_apart_case() {
  ResolverCase far;
  far.name = "far_apart";
  far.grid = Grid(14, 5);
  std::vector<Cell> a, b;
  for (int x = 0; x <= 4; ++x) a.push_back({x, 0});
  for (int y = 1; y <= 4; ++y) a.push_back({4, y});
  for (int x = 13; x >= 9; --x) b.push_back({x, 0});
  for (int y = 1; y <= 4; ++y) b.push_back({9, y});
  far.raw = plan_from_paths(far.grid, {a, b});
  far.query = query_for_plan(far.raw, {0.35});
  far.input = naive_pull(far.grid, far.query, far.raw);
  return far;
}

// Runs `body` on a fresh resolver for each case, turning a null resolver or an
// exception into a violation.
template <class Body>
Violations for_each_case(const ResolverFactory& make, const std::vector<ResolverCase>& cases, Body body) {
  Violations v;
  for (const ResolverCase& c : cases) {
    const std::shared_ptr<ConflictResolver> r = make_or_note(make, v);
    if (!r) return v;
    body(*r, c, v);
  }
  return v;
}

double total_length(const std::vector<Trajectory>& ts) {
  double s = 0.0;
  for (const Trajectory& t : ts) s += t.length();
  return s;
}

}  // namespace

std::vector<ResolverCase> colliding_cases() {
  return {diagonal_crossing_case(), head_on_case(), random_case(23, 14, 16, 1),
          random_case(20, 13, 14, 101, {0.2, 0.45, 0.3}), random_case(17, 11, 10, 201, {0.35}, 7.5)};
}

std::vector<ResolverCase> gain_cases() {
  // One conflict each (the diagonal crossing, then seeded random maps), where
  // delaying one agent repairs it (tests/sdk checks that such a repair exists).
  return {diagonal_crossing_case(),   random_case(31, 17, 8, 7),  random_case(35, 21, 12, 51),
          random_case(33, 19, 10, 71), random_case(24, 17, 8, 81), random_case(29, 13, 8, 41)};
}

Violations check_resolver_repairs(const ResolverFactory& make) {
  return for_each_case(make, colliding_cases(), [](ConflictResolver& r, const ResolverCase& c, Violations& v) {
    const Outcome o = run(r, c, Deadline::in_seconds(60));
    if (!o.status.ok()) v.push_back(c.name + ": resolve() failed: " + o.status.describe());
    check_valid(c, o, v);
  });
}

Violations check_resolver_speed_limit(const ResolverFactory& make) {
  return for_each_case(make, colliding_cases(), [](ConflictResolver& r, const ResolverCase& c, Violations& v) {
    const Outcome o = run(r, c, Deadline::in_seconds(60));
    for (std::size_t i = 0; i < o.out.size(); ++i)
      if (o.out[i].max_speed() > std::sqrt(2.0) + 1e-9)
        v.push_back(c.name + ": agent " + std::to_string(i) + " moves at " + std::to_string(o.out[i].max_speed()) +
                    " cells per time unit, above the top speed sqrt(2)");
  });
}

Violations check_resolver_keeps_agents_in_no_conflict(const ResolverFactory& make) {
  return for_each_case(make, colliding_cases(), [](ConflictResolver& r, const ResolverCase& c, Violations& v) {
    std::vector<char> involved(c.input.size(), 0);
    for (const PairConflict& pc : validate(c.grid, c.input, radii_of(c.query)).conflicts)
      involved[pc.a] = involved[pc.b] = 1;
    const Outcome o = run(r, c, Deadline::in_seconds(60));
    if (o.out.size() != c.input.size()) return;  // check_resolver_repairs says so
    for (std::size_t i = 0; i < o.out.size(); ++i)
      if (!involved[i])
        if (std::string d = first_difference(c.input[i], o.out[i]); !d.empty())
          v.push_back(c.name + ": agent " + std::to_string(i) +
                      " was in no conflict but the resolver changed it (" + d + ")");
  });
}

Violations check_resolver_keeps_conflict_free_input(const ResolverFactory& make) {
  ResolverCase raw = random_case(23, 14, 16, 1);
  raw.name += "_raw";
  raw.input = to_trajectories(raw.grid, raw.raw, raw.query.start_time);
  return for_each_case(make, {far_apart_case(), raw}, [](ConflictResolver& r, const ResolverCase& c, Violations& v) {
    const Outcome o = run(r, c, Deadline::in_seconds(60));
    if (!o.status.ok()) v.push_back(c.name + ": resolve() failed on a conflict-free input: " + o.status.describe());
    if (o.out.size() != c.input.size()) {
      v.push_back(c.name + ": returned " + std::to_string(o.out.size()) + " trajectories for " +
                  std::to_string(c.input.size()) + " agents");
      return;
    }
    for (std::size_t i = 0; i < o.out.size(); ++i)
      if (std::string d = first_difference(c.input[i], o.out[i]); !d.empty())
        v.push_back(c.name + ": the input has no conflict but agent " + std::to_string(i) + " was changed (" +
                    d + ")");
  });
}

Violations check_resolver_keeps_smoothing_gain(const ResolverFactory& make) {
  double raw_total = 0.0, smoothed_total = 0.0, out_total = 0.0;
  std::ostringstream per_case;
  Violations v = for_each_case(make, gain_cases(), [&](ConflictResolver& r, const ResolverCase& c, Violations& vs) {
    const Outcome o = run(r, c, Deadline::in_seconds(60));
    if (o.out.size() != c.input.size()) {
      vs.push_back(c.name + ": returned the wrong number of trajectories");
      return;
    }
    const double raw = total_length(to_trajectories(c.grid, c.raw, c.query.start_time));
    const double in = total_length(c.input), out = total_length(o.out);
    raw_total += raw;
    smoothed_total += in;
    out_total += out;
    per_case << " " << c.name << " " << (raw - out) / (raw - in);
  });
  const double gain = raw_total - smoothed_total, kept = raw_total - out_total;
  if (v.empty() && kept < kMinGainKept * gain)
    v.push_back("kept " + std::to_string(100.0 * kept / gain) + " % of the length smoothing gained (raw " +
                std::to_string(raw_total) + ", smoothed " + std::to_string(smoothed_total) + ", repaired " +
                std::to_string(out_total) + "), the contract asks for at least " +
                std::to_string(100.0 * kMinGainKept) + " %: the resolver undoes smoothing it need not undo "
                "(per case:" + per_case.str() + ")");
  return v;
}

Violations check_resolver_expired_deadline(const ResolverFactory& make) {
  return for_each_case(make, colliding_cases(), [](ConflictResolver& r, const ResolverCase& c, Violations& v) {
    const Deadline past(Deadline::Clock::now() - std::chrono::seconds(1));
    const Outcome o = run(r, c, past);
    if (!o.status.ok() && o.status.code != Code::Timeout)
      v.push_back(c.name + ": an expired deadline must give ok or Timeout, got " + o.status.describe());
    if (o.status.ok()) check_valid(c, o, v);  // a Timeout's output is discarded
  });
}

Violations check_resolver_cancel_flag(const ResolverFactory& make) {
  std::atomic<bool> cancel{true};
  return for_each_case(make, colliding_cases(), [&](ConflictResolver& r, const ResolverCase& c, Violations& v) {
    const Outcome o = run(r, c, Deadline::in_seconds(60, &cancel));
    if (!o.status.ok() && o.status.code != Code::Timeout && o.status.code != Code::Cancelled)
      v.push_back(c.name + ": a raised cancel flag must give ok, Timeout or Cancelled, got " + o.status.describe());
    if (o.status.ok()) check_valid(c, o, v);  // a Timeout's output is discarded
  });
}

Violations check_resolver_deterministic(const ResolverFactory& make) {
  return for_each_case(make, colliding_cases(), [&](ConflictResolver& r1, const ResolverCase& c, Violations& v) {
    auto r2 = make();
    const Outcome a = run(r1, c, Deadline::in_seconds(60));
    const Outcome b = run(*r2, c, Deadline::in_seconds(60));
    const Outcome again = run(r1, c, Deadline::in_seconds(60));
    for (const Outcome* o : {&b, &again}) {
      const char* which = o == &b ? "a second instance" : "a second run of one instance";
      if (a.out.size() != o->out.size()) {
        v.push_back(c.name + ": " + which + " returned a different number of trajectories");
        continue;
      }
      for (std::size_t i = 0; i < a.out.size(); ++i)
        if (std::string d = first_difference(a.out[i], o->out[i]); !d.empty()) {
          v.push_back(c.name + ": " + which + " gave agent " + std::to_string(i) + " another trajectory (" + d + ")");
          break;
        }
    }
  });
}

Violations check_resolver_reusable(const ResolverFactory& make) {
  Violations v;
  std::shared_ptr<ConflictResolver> r = make();
  if (!r) return {"the factory returned no resolver"};
  const auto cases = colliding_cases();
  for (int round = 0; round < 2; ++round)
    for (const ResolverCase& c : cases) {
      const Outcome o = run(*r, c, Deadline::in_seconds(60));
      if (!o.status.ok()) v.push_back(c.name + " (round " + std::to_string(round + 1) + "): " + o.status.describe());
      check_valid(c, o, v);
    }
  return v;
}

// A program may link this library for its builders alone.
bool link_ResolverContract() { return true; }

GTEST_ALLOW_UNINSTANTIATED_PARAMETERIZED_TEST(ResolverContract);

TEST_P(ResolverContract, RepairsEveryCollidingInput) { expect_none(check_resolver_repairs(GetParam().make)); }
TEST_P(ResolverContract, KeepsTheSpeedLimit) { expect_none(check_resolver_speed_limit(GetParam().make)); }
TEST_P(ResolverContract, LeavesAgentsInNoConflictAsTheyCame) {
  expect_none(check_resolver_keeps_agents_in_no_conflict(GetParam().make));
}
TEST_P(ResolverContract, ReturnsConflictFreeInputUnchanged) {
  expect_none(check_resolver_keeps_conflict_free_input(GetParam().make));
}
TEST_P(ResolverContract, KeepsMostOfTheSmoothingGain) {
  expect_none(check_resolver_keeps_smoothing_gain(GetParam().make));
}
TEST_P(ResolverContract, ExpiredDeadlineGivesTimeoutOrAValidPlan) {
  expect_none(check_resolver_expired_deadline(GetParam().make));
}
TEST_P(ResolverContract, RaisedCancelFlagGivesCancelledOrAValidPlan) {
  expect_none(check_resolver_cancel_flag(GetParam().make));
}
TEST_P(ResolverContract, SameOutputOnTwoRuns) { expect_none(check_resolver_deterministic(GetParam().make)); }
TEST_P(ResolverContract, OneInstanceResolvesSeveralProblems) {
  expect_none(check_resolver_reusable(GetParam().make));
}

}  // namespace taut::testing
