// LoRR 2026 delay sampling against its definition: event rates, duration
// bounds and means, the available mask, determinism, the tick-to-step
// conversion; fixed delays by step.
#include "taut/runtime/lorr_delays.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <set>

namespace taut {
namespace {

LorrDelayConfig config(LorrDelayConfig::Events events, double p, int lo, int hi,
                       LorrDelayConfig::Durations durations = LorrDelayConfig::Durations::Uniform) {
  LorrDelayConfig c;
  c.seed = 7;
  c.events = events;
  c.p_delay = p;
  c.min_delay = lo;
  c.max_delay = hi;
  c.durations = durations;
  return c;
}

// Events per available agent and tick, and the durations drawn.
struct Sample {
  double per_available = 0.0;
  double per_tick = 0.0;
  std::vector<int> durations;
};

Sample run(const LorrDelayConfig& c, std::size_t n, int ticks) {
  LorrDelayTicks gen(c, n);
  Sample s;
  double available = 0.0, events = 0.0;
  for (int t = 0; t < ticks; ++t) {
    std::size_t free_now = 0;
    for (std::size_t i = 0; i < n; ++i) free_now += gen.remaining(i) <= 1;  // free at this tick
    const auto ev = gen.tick();
    available += double(free_now);
    events += double(ev.size());
    for (const auto& [a, d] : ev) s.durations.push_back(d);
  }
  s.per_available = events / available;
  s.per_tick = events / ticks;
  return s;
}

double mean(const std::vector<int>& v) {
  double m = 0.0;
  for (int x : v) m += x;
  return m / double(v.size());
}

TEST(LorrDelayTicks, BernoulliDelaysEachAvailableAgentWithProbabilityP) {
  const Sample s = run(config(LorrDelayConfig::Events::Bernoulli, 0.02, 1, 4), 500, 2000);
  // About 20,000 events: the rate is within 3 % of p.
  EXPECT_NEAR(s.per_available, 0.02, 0.02 * 0.03);
}

TEST(LorrDelayTicks, PoissonDrawsTeamSizeTimesPEventsPerTick) {
  const Sample s = run(config(LorrDelayConfig::Events::Poisson, 0.004, 1, 2), 1000, 3000);
  EXPECT_NEAR(s.per_tick, 4.0, 4.0 * 0.03);
}

TEST(LorrDelayTicks, PoissonNeverDelaysMoreThanAreAvailable) {
  // Rate 10 a tick for 10 agents with long delays: the count is capped.
  LorrDelayTicks gen(config(LorrDelayConfig::Events::Poisson, 1.0, 50, 50), 10);
  std::size_t total = 0;
  for (int t = 0; t < 100; ++t) {
    std::size_t available = 0;
    for (std::size_t i = 0; i < 10; ++i) available += gen.remaining(i) <= 1;
    const std::size_t k = gen.tick().size();
    EXPECT_LE(k, available);
    total += k;
  }
  EXPECT_GT(total, 10u);  // delays again once the first ones end
}

TEST(LorrDelayTicks, UniformDurationsCoverTheBoundsWithTheirMean) {
  const Sample s = run(config(LorrDelayConfig::Events::Bernoulli, 0.05, 3, 9), 400, 1000);
  const std::set<int> seen(s.durations.begin(), s.durations.end());
  EXPECT_EQ(seen, (std::set<int>{3, 4, 5, 6, 7, 8, 9}));
  EXPECT_NEAR(mean(s.durations), 6.0, 0.1);
}

TEST(LorrDelayTicks, GaussianDurationsAreClampedRoundedNormals) {
  auto c = config(LorrDelayConfig::Events::Bernoulli, 0.05, 10, 25, LorrDelayConfig::Durations::Gaussian);
  c.gauss_mean_ratio = 0.3;
  c.gauss_std_ratio = 0.1;  // mean 14.5, deviation 1.5: clamping is rare
  const Sample s = run(c, 400, 1000);
  for (int d : s.durations) {
    EXPECT_GE(d, 10);
    EXPECT_LE(d, 25);
  }
  EXPECT_NEAR(mean(s.durations), 14.5, 0.1);
  double var = 0.0;
  const double m = mean(s.durations);
  for (int d : s.durations) var += (d - m) * (d - m);
  EXPECT_NEAR(std::sqrt(var / double(s.durations.size())), 1.5, 0.15);
  // A deviation of 0 is the rounded mean.
  c.gauss_std_ratio = 0.0;
  for (int d : run(c, 100, 200).durations) EXPECT_EQ(d, 15);  // round(14.5)
}

TEST(LorrDelayTicks, ADelayedAgentIsNotDelayedAgainUntilItsDelayEnds) {
  LorrDelayTicks gen(config(LorrDelayConfig::Events::Bernoulli, 1.0, 4, 4), 3);
  std::map<int, std::vector<int>> starts;
  for (int t = 0; t < 12; ++t)
    for (const auto& [a, d] : gen.tick()) starts[a].push_back(t);
  for (int a = 0; a < 3; ++a) EXPECT_EQ(starts[a], (std::vector<int>{0, 4, 8}));
}

TEST(LorrDelayTicks, OnlyAllowedAgentsAreDelayed) {
  LorrDelayTicks gen(config(LorrDelayConfig::Events::Bernoulli, 1.0, 1, 1), 4);
  const std::vector<std::uint8_t> allowed{0, 1, 0, 1};
  for (int t = 0; t < 10; ++t)
    for (const auto& [a, d] : gen.tick(&allowed)) EXPECT_TRUE(allowed[std::size_t(a)]) << a;
}

TEST(LorrDelayTicks, TheSameSeedGivesTheSameDelays) {
  auto c = config(LorrDelayConfig::Events::Poisson, 0.01, 1, 10);
  LorrDelayTicks a(c, 300), b(c, 300);
  c.seed = 8;
  LorrDelayTicks other(c, 300);
  bool differs = false;
  for (int t = 0; t < 200; ++t) {
    const auto ea = a.tick(), eb = b.tick(), eo = other.tick();
    EXPECT_EQ(ea, eb);
    differs |= ea != eo;
  }
  EXPECT_TRUE(differs);
}

TEST(LorrDelays, TicksPerStepConvertDurationsToSteps) {
  // Three ticks a step, delays of 2 to 8 ticks: held 1 to ceil((2 + 8) / 3) = 4 steps.
  auto c = config(LorrDelayConfig::Events::Bernoulli, 0.01, 2, 8);
  LorrDelays delays(c, 500, 3);
  LorrDelays one(c, 500, 1);
  const std::vector<std::uint8_t> all(500, 1);
  std::size_t events = 0, events_one = 0;
  std::set<int> held;
  for (std::int64_t step = 0; step < 600; ++step) {
    std::vector<DelayEvent> out, out_one;
    delays.delays_at(step, all, out);
    one.delays_at(step, all, out_one);
    std::set<int> agents;
    for (const DelayEvent& e : out) {
      EXPECT_EQ(e.step, step);
      EXPECT_TRUE(agents.insert(e.agent).second) << "one event per agent and step";
      held.insert(e.duration);
    }
    events += out.size();
    events_one += out_one.size();
  }
  EXPECT_EQ(*held.begin(), 1);
  EXPECT_EQ(*held.rbegin(), 4);
  // Three draws a step: close to three times as many events as one a step.
  EXPECT_NEAR(double(events) / double(events_one), 3.0, 0.3);
}

TEST(ScheduledDelays, GivesEachStepsDelaysToAvailableAgents) {
  ScheduledDelays d({{5, 1, 3}, {2, 0, 1}, {5, 2, 4}});
  const std::vector<std::uint8_t> available{1, 1, 0};
  std::vector<DelayEvent> out;
  for (std::int64_t s = 0; s < 8; ++s) d.delays_at(s, available, out);
  ASSERT_EQ(out.size(), 2u);  // agent 2 was not available at step 5
  EXPECT_EQ(out[0].step, 2);
  EXPECT_EQ(out[1].agent, 1);
  EXPECT_EQ(out[1].duration, 3);
}

TEST(DefaultDelayConfig, IsTheWarehouseExamplesDurationsWithTheGivenProbability) {
  const LorrDelayConfig c = default_delay_config(0.01, 3);
  EXPECT_EQ(c.min_delay, 2);
  EXPECT_EQ(c.max_delay, 8);
  EXPECT_DOUBLE_EQ(c.p_delay, 0.01);
  EXPECT_EQ(c.seed, 3u);
  EXPECT_EQ(c.durations, LorrDelayConfig::Durations::Gaussian);
}

}  // namespace
}  // namespace taut
