// The resolver contract suite (see resolver_contract.hpp); its problems are
// built in resolver_cases.cpp.
#include "taut/testing/resolver_contract.hpp"

#include <atomic>
#include <cctype>
#include <chrono>
#include <cmath>

#include <spdlog/logger.h>

#include "taut/core/validator.hpp"
#include "taut/plugin/params.hpp"
#include "taut/runtime/registry.hpp"

namespace taut::testing {

// ---------------------------------------------------------------- factories

ResolverFactory registry_resolver(std::string type, std::string params_toml, std::string plugin_dir) {
  auto registry = std::make_shared<std::shared_ptr<Registry>>();
  return [=]() -> std::shared_ptr<ConflictResolver> {
    if (!*registry) {
      *registry = std::make_shared<Registry>();
      if (!plugin_dir.empty()) (*registry)->add_search_path(plugin_dir);
      (*registry)->scan();
    }
    auto resolver = (*registry)->create<ConflictResolver>(type);
    if (!resolver) throw Error(Code::PluginError, "'" + type + "' is not a conflict resolver");
    resolver->set_context({"resolver", std::make_shared<spdlog::logger>("resolver")});
    const Params params = Params::from_toml(params_toml, "<" + type + " contract params>");
    const Status st = resolver->configure(params);
    if (!st.ok()) throw Error(st.code, st.describe());
    for (const std::string& key : params.unread_keys())
      throw Error(Code::ConfigError, params.where(key) + ": " + type + " did not read key '" + key + "'");
    return resolver;
  };
}

std::shared_ptr<ConflictResolver> ResolverContract::make() const {
  auto r = GetParam().make();
  EXPECT_NE(r, nullptr) << "the factory returned no resolver";
  return r;
}

void PrintTo(const ResolverContractParam& p, std::ostream* os) { *os << p.name; }

std::string contract_test_name(const ::testing::TestParamInfo<ResolverContractParam>& info) {
  std::string s = info.param.name;
  for (char& c : s)
    if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
  return s;
}

// ---------------------------------------------------------------- the cases

namespace {

struct Outcome {
  Status status;
  std::vector<Trajectory> out;
  Stats stats;
  double seconds = 0.0;
};

Outcome run(ConflictResolver& r, const ResolverCase& c, const Deadline& deadline) {
  Outcome o;
  o.out = c.input;
  const auto t = std::chrono::steady_clock::now();
  o.status = r.resolve(c.problem(), c.raw, o.out, o.stats, deadline);
  o.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
  return o;
}

// The colliding problems every resolver must repair, each checked first: the
// raw plan is safe and the input collides.
std::vector<ResolverCase> colliding_cases() {
  std::vector<ResolverCase> cases{diagonal_crossing_case(), head_on_case(),
                                  random_case(23, 14, 16, 1),
                                  random_case(20, 13, 14, 101, {0.2, 0.45, 0.3}),
                                  random_case(17, 11, 10, 201, {0.35}, 7.5)};
  for (const ResolverCase& c : cases) {
    const auto radii = radii_of(c.query);
    EXPECT_FALSE(c.input.empty()) << c.name << ": no colliding input was found";
    EXPECT_TRUE(validate(c.grid, to_trajectories(c.grid, c.raw, c.query.start_time), radii).ok())
        << c.name << ": the raw plan collides";
    EXPECT_FALSE(validate(c.grid, c.input, radii).conflicts.empty()) << c.name << ": input does not collide";
  }
  return cases;
}

void expect_valid(const ResolverCase& c, const Outcome& o) {
  const ValidationReport v = validate(c.grid, o.out, radii_of(c.query));
  EXPECT_TRUE(v.ok()) << c.name << ": " << v.conflicts.size() << " colliding pair(s), "
                      << v.obstacles.size() << " obstacle hit(s), " << v.malformed.size()
                      << " malformed";
  ASSERT_EQ(o.out.size(), c.input.size()) << c.name;
  for (std::size_t i = 0; i < o.out.size(); ++i) {
    ASSERT_FALSE(o.out[i].empty()) << c.name << ": agent " << i;
    EXPECT_LT((o.out[i].waypoints.front().pos() - c.input[i].waypoints.front().pos()).norm(), 1e-9)
        << c.name << ": agent " << i << " moved its start";
    EXPECT_NEAR(o.out[i].start_time(), c.input[i].start_time(), 1e-9) << c.name << ": agent " << i;
    EXPECT_LT((o.out[i].waypoints.back().pos() - c.input[i].waypoints.back().pos()).norm(), 1e-9)
        << c.name << ": agent " << i << " moved its goal";
  }
  if (auto it = o.stats.find("conflicts_remaining"); it != o.stats.end())
    EXPECT_EQ(it->second, 0.0) << c.name;
}

}  // namespace

// A program may link this library for its builders alone.
GTEST_ALLOW_UNINSTANTIATED_PARAMETERIZED_TEST(ResolverContract);

TEST_P(ResolverContract, RepairsEveryCollidingInput) {
  for (const ResolverCase& c : colliding_cases()) {
    auto r = make();
    ASSERT_NE(r, nullptr);
    const Outcome o = run(*r, c, Deadline::in_seconds(60));
    EXPECT_TRUE(o.status.ok()) << c.name << ": " << o.status.describe();
    expect_valid(c, o);
  }
}

TEST_P(ResolverContract, KeepsTheSpeedLimit) {
  for (const ResolverCase& c : colliding_cases()) {
    auto r = make();
    ASSERT_NE(r, nullptr);
    const Outcome o = run(*r, c, Deadline::in_seconds(60));
    for (std::size_t i = 0; i < o.out.size(); ++i)
      EXPECT_LE(o.out[i].max_speed(), std::sqrt(2.0) + 1e-9) << c.name << ": agent " << i;
  }
}

TEST_P(ResolverContract, ReturnsConflictFreeInputUnchanged) {
  // The raw plan itself, and two straightened paths far apart.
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
  ASSERT_EQ(far.input[0].waypoints.size(), 2u);  // straightened indeed
  ResolverCase raw = random_case(23, 14, 16, 1);
  raw.input = to_trajectories(raw.grid, raw.raw, raw.query.start_time);
  for (const ResolverCase* c : {&far, &raw}) {
    ASSERT_TRUE(validate(c->grid, c->input, radii_of(c->query)).ok()) << c->name;
    auto r = make();
    ASSERT_NE(r, nullptr);
    const Outcome o = run(*r, *c, Deadline::in_seconds(60));
    EXPECT_TRUE(o.status.ok()) << c->name << ": " << o.status.describe();
    ASSERT_EQ(o.out.size(), c->input.size());
    for (std::size_t i = 0; i < o.out.size(); ++i) {
      ASSERT_EQ(o.out[i].waypoints.size(), c->input[i].waypoints.size()) << c->name << " agent " << i;
      for (std::size_t k = 0; k < o.out[i].waypoints.size(); ++k) {
        EXPECT_EQ(o.out[i].waypoints[k].t, c->input[i].waypoints[k].t);
        EXPECT_EQ(o.out[i].waypoints[k].x, c->input[i].waypoints[k].x);
        EXPECT_EQ(o.out[i].waypoints[k].y, c->input[i].waypoints[k].y);
      }
    }
  }
}

TEST_P(ResolverContract, ExpiredDeadlineReturnsPromptlyWithValidPlan) {
  for (const ResolverCase& c : colliding_cases()) {
    auto r = make();
    ASSERT_NE(r, nullptr);
    const Deadline past(Deadline::Clock::now() - std::chrono::seconds(1));
    const Outcome o = run(*r, c, past);
    EXPECT_LT(o.seconds, 1.0) << c.name;
    EXPECT_TRUE(o.status.ok() || o.status.code == Code::Timeout) << c.name << ": " << o.status.describe();
    expect_valid(c, o);
  }
}

TEST_P(ResolverContract, RaisedCancelFlagReturnsValidPlan) {
  std::atomic<bool> cancel{true};
  for (const ResolverCase& c : colliding_cases()) {
    auto r = make();
    ASSERT_NE(r, nullptr);
    const Outcome o = run(*r, c, Deadline::in_seconds(60, &cancel));
    EXPECT_LT(o.seconds, 1.0) << c.name;
    EXPECT_TRUE(o.status.ok() || o.status.code == Code::Timeout || o.status.code == Code::Cancelled)
        << c.name << ": " << o.status.describe();
    expect_valid(c, o);
  }
}

TEST_P(ResolverContract, SameOutputOnTwoRuns) {
  for (const ResolverCase& c : colliding_cases()) {
    auto r1 = make(), r2 = make();
    ASSERT_NE(r1, nullptr);
    ASSERT_NE(r2, nullptr);
    const Outcome a = run(*r1, c, Deadline::in_seconds(60));
    const Outcome b = run(*r2, c, Deadline::in_seconds(60));
    const Outcome again = run(*r1, c, Deadline::in_seconds(60));
    for (const Outcome* o : {&b, &again}) {
      ASSERT_EQ(a.out.size(), o->out.size());
      for (std::size_t i = 0; i < a.out.size(); ++i) {
        ASSERT_EQ(a.out[i].waypoints.size(), o->out[i].waypoints.size()) << c.name << " agent " << i;
        for (std::size_t k = 0; k < a.out[i].waypoints.size(); ++k) {
          EXPECT_EQ(a.out[i].waypoints[k].t, o->out[i].waypoints[k].t) << c.name << " agent " << i;
          EXPECT_EQ(a.out[i].waypoints[k].x, o->out[i].waypoints[k].x) << c.name << " agent " << i;
          EXPECT_EQ(a.out[i].waypoints[k].y, o->out[i].waypoints[k].y) << c.name << " agent " << i;
        }
      }
    }
  }
}

TEST_P(ResolverContract, OneInstanceResolvesSeveralProblems) {
  auto r = make();
  ASSERT_NE(r, nullptr);
  const auto cases = colliding_cases();
  for (int round = 0; round < 2; ++round)
    for (const ResolverCase& c : cases) {
      const Outcome o = run(*r, c, Deadline::in_seconds(60));
      EXPECT_TRUE(o.status.ok()) << c.name << ": " << o.status.describe();
      expect_valid(c, o);
    }
}

}  // namespace taut::testing
