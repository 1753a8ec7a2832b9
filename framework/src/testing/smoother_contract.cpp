// The smoother contract suite (see smoother_contract.hpp).
#include "taut/testing/smoother_contract.hpp"

#include <chrono>
#include <cmath>

#include "taut/core/validator.hpp"
#include "taut_testing_util.hpp"

namespace taut::testing {

namespace {

struct Outcome {
  Status status;
  std::vector<Trajectory> out;
};

Outcome run(Smoother& s, const ResolverCase& c, const Deadline& deadline) {
  Outcome o;
  o.out = c.input;
  Stats stats;
  try {
    o.status = s.smooth(c.problem(), c.raw, o.out, stats, deadline);
  } catch (const std::exception& e) {
    o.status = Status::error(Code::PluginError, std::string("smooth() threw: ") + e.what());
  }
  return o;
}

// Runs `body(outcome, case, violations)` for each case on a fresh smoother.
template <class Body>
Violations for_each_case(const SmootherFactory& make, Body body, bool expired = false) {
  Violations v;
  for (const ResolverCase& c : smoother_cases()) {
    const std::shared_ptr<Smoother> s = make_or_note(make, v);
    if (!s) return v;
    const Deadline deadline =
        expired ? Deadline(Deadline::Clock::now() - std::chrono::seconds(1)) : Deadline::in_seconds(60);
    const Outcome o = run(*s, c, deadline);
    if (!o.status.ok() && !(expired && o.status.code == Code::Timeout))
      v.push_back(c.name + ": smooth() failed: " + o.status.describe());
    if (o.out.size() != c.input.size()) {
      v.push_back(c.name + ": returned " + std::to_string(o.out.size()) + " trajectories for " +
                  std::to_string(c.input.size()) + " agents");
      continue;
    }
    body(o, c, v);
  }
  return v;
}

void lengths(const Outcome& o, const ResolverCase& c, Violations& v) {
  for (std::size_t i = 0; i < o.out.size(); ++i)
    if (o.out[i].length() > c.input[i].length() + 1e-9)
      v.push_back(c.name + ": agent " + std::to_string(i) + "'s path grew from " +
                  std::to_string(c.input[i].length()) + " to " + std::to_string(o.out[i].length()) +
                  " cells (a smoother must never lengthen a path)");
}

void endpoints(const Outcome& o, const ResolverCase& c, Violations& v) {
  for (std::size_t i = 0; i < o.out.size(); ++i) check_endpoints(c.name + ": ", i, c.input[i], o.out[i], true, v);
}

void walls(const Outcome& o, const ResolverCase& c, Violations& v) {
  ValidatorOptions opt;
  opt.check_pairs = false;
  const ValidationReport r = validate(c.grid, o.out, radii_of(c.query), opt);
  for (const ObstacleViolation& ob : r.obstacles)
    v.push_back(c.name + ": agent " + std::to_string(ob.agent) + "'s disk hits " +
                (ob.cell.x < 0 ? std::string("the map border") : "the blocked cell " + point_text(ob.cell.x, ob.cell.y)) +
                " from t " + std::to_string(ob.time));
  for (int a : r.malformed)
    v.push_back(c.name + ": agent " + std::to_string(a) + "'s trajectory is empty or its times do not increase");
  for (std::size_t i = 0; i < o.out.size(); ++i)
    if (o.out[i].max_speed() > std::sqrt(2.0) + 1e-9)
      v.push_back(c.name + ": agent " + std::to_string(i) + " moves at " + std::to_string(o.out[i].max_speed()) +
                  " cells per time unit, above the top speed sqrt(2)");
}

}  // namespace

std::vector<ResolverCase> smoother_cases() {
  std::vector<ResolverCase> cases{diagonal_crossing_case(), head_on_case(), random_case(23, 14, 16, 1),
                                  random_case(20, 13, 14, 101, {0.2, 0.45, 0.3}),
                                  random_case(17, 11, 10, 201, {0.35}, 7.5)};
  for (ResolverCase& c : cases) c.input = to_trajectories(c.grid, c.raw, c.query.start_time);
  return cases;
}

Violations check_smoother_never_lengthens(const SmootherFactory& make) { return for_each_case(make, lengths); }
Violations check_smoother_keeps_endpoints_and_arrivals(const SmootherFactory& make) {
  return for_each_case(make, endpoints);
}
Violations check_smoother_stays_clear_of_walls(const SmootherFactory& make) { return for_each_case(make, walls); }

Violations check_smoother_expired_deadline(const SmootherFactory& make) {
  auto timed = [&](const Outcome& o, const ResolverCase& c, Violations& vs) {
    lengths(o, c, vs);
    endpoints(o, c, vs);
    walls(o, c, vs);
  };
  return for_each_case(make, timed, true);
}

Violations check_smoother_deterministic(const SmootherFactory& make) {
  Violations v;
  std::shared_ptr<Smoother> a = make(), b = make();
  if (!a || !b) return {"the factory returned no smoother"};
  for (const ResolverCase& c : smoother_cases()) {
    const Outcome first = run(*a, c, Deadline::in_seconds(60));
    const Outcome other = run(*b, c, Deadline::in_seconds(60));
    const Outcome again = run(*a, c, Deadline::in_seconds(60));
    for (const Outcome* o : {&other, &again}) {
      const char* which = o == &other ? "a second instance" : "a second run of one instance";
      if (o->out.size() != first.out.size()) {
        v.push_back(c.name + ": " + which + " returned a different number of trajectories");
        continue;
      }
      for (std::size_t i = 0; i < first.out.size(); ++i)
        if (std::string d = first_difference(first.out[i], o->out[i]); !d.empty()) {
          v.push_back(c.name + ": " + which + " gave agent " + std::to_string(i) + " another trajectory (" + d + ")");
          break;
        }
    }
  }
  return v;
}

bool link_SmootherContract() { return true; }

GTEST_ALLOW_UNINSTANTIATED_PARAMETERIZED_TEST(SmootherContract);

TEST_P(SmootherContract, NeverLengthensAPath) { expect_none(check_smoother_never_lengthens(GetParam().make)); }
TEST_P(SmootherContract, KeepsStartsGoalsAndArrivalTimes) {
  expect_none(check_smoother_keeps_endpoints_and_arrivals(GetParam().make));
}
TEST_P(SmootherContract, StaysClearOfWallsWithinTheSpeedLimit) {
  expect_none(check_smoother_stays_clear_of_walls(GetParam().make));
}
TEST_P(SmootherContract, ExpiredDeadlineKeepsTheRules) {
  expect_none(check_smoother_expired_deadline(GetParam().make));
}
TEST_P(SmootherContract, SameOutputOnTwoRuns) { expect_none(check_smoother_deterministic(GetParam().make)); }

}  // namespace taut::testing
