#include "taut/runtime/lorr_delays.hpp"

#include <algorithm>
#include <cmath>

namespace taut {

LorrDelayTicks::LorrDelayTicks(const LorrDelayConfig& config, std::size_t team_size)
    : config_(config), remaining_(team_size, 0), rng_(config.seed) {}

std::int32_t LorrDelayTicks::duration() {
  const int lo = config_.min_delay, hi = config_.max_delay;
  if (lo == hi) return lo;
  if (config_.durations == LorrDelayConfig::Durations::Uniform)
    return std::uniform_int_distribution<int>(lo, hi)(rng_);
  const double span = double(hi - lo);
  const double mean = lo + span * config_.gauss_mean_ratio, sd = span * config_.gauss_std_ratio;
  const double x = sd > 0.0 ? std::normal_distribution<double>(mean, sd)(rng_) : mean;
  return std::int32_t(std::clamp<long long>(std::llround(x), lo, hi));
}

std::vector<std::pair<std::int32_t, std::int32_t>> LorrDelayTicks::tick(const std::vector<std::uint8_t>* allowed) {
  std::vector<std::int32_t> available;
  for (std::size_t i = 0; i < remaining_.size(); ++i) {
    if (remaining_[i] > 0) --remaining_[i];
    if (remaining_[i] == 0 && (!allowed || (*allowed)[i])) available.push_back(std::int32_t(i));
  }
  std::vector<std::int32_t> chosen;
  if (!available.empty()) {
    if (config_.events == LorrDelayConfig::Events::Bernoulli) {
      std::bernoulli_distribution coin(config_.p_delay);
      for (std::int32_t a : available)
        if (coin(rng_)) chosen.push_back(a);
    } else {
      const double rate = double(remaining_.size()) * config_.p_delay;
      const std::size_t k = rate > 0.0 ? std::size_t(std::poisson_distribution<long long>(rate)(rng_)) : 0;
      if (k > 0) {
        std::shuffle(available.begin(), available.end(), rng_);
        available.resize(std::min(k, available.size()));
        chosen = std::move(available);
      }
    }
  }
  std::vector<std::pair<std::int32_t, std::int32_t>> events;
  events.reserve(chosen.size());
  for (std::int32_t a : chosen) {
    const std::int32_t d = duration();
    remaining_[std::size_t(a)] = d;
    events.emplace_back(a, d);
  }
  return events;
}

LorrDelays::LorrDelays(const LorrDelayConfig& config, std::size_t team_size, int ticks_per_step)
    : ticks_(config, team_size), ticks_per_step_(std::max(1, ticks_per_step)) {}

void LorrDelays::delays_at(std::int64_t step, const std::vector<std::uint8_t>& available,
                           std::vector<DelayEvent>& out) {
  // The ticks of one step. An agent delayed at tick k for d ticks is held
  // through tick k + d - 1 of the step, so for ceil((k + d) / ticks) steps;
  // two delays of one agent within a step make one event that covers both.
  const std::size_t first = out.size();
  for (int k = 0; k < ticks_per_step_; ++k)
    for (const auto& [agent, ticks] : ticks_.tick(&available)) {
      const auto held = std::int32_t((std::int64_t(k) + ticks + ticks_per_step_ - 1) / ticks_per_step_);
      auto same = std::find_if(out.begin() + std::ptrdiff_t(first), out.end(),
                               [a = agent](const DelayEvent& e) { return e.agent == a; });
      if (same == out.end())
        out.push_back({step, agent, std::max<std::int32_t>(1, held)});
      else
        same->duration = std::max(same->duration, held);
    }
}

ScheduledDelays::ScheduledDelays(std::vector<DelayEvent> events) : events_(std::move(events)) {
  std::stable_sort(events_.begin(), events_.end(),
                   [](const DelayEvent& a, const DelayEvent& b) { return a.step < b.step; });
}

void ScheduledDelays::delays_at(std::int64_t step, const std::vector<std::uint8_t>& available,
                                std::vector<DelayEvent>& out) {
  while (next_ < events_.size() && events_[next_].step < step) ++next_;
  for (; next_ < events_.size() && events_[next_].step == step; ++next_) {
    const DelayEvent& e = events_[next_];
    if (e.agent >= 0 && std::size_t(e.agent) < available.size() && available[std::size_t(e.agent)])
      out.push_back(e);
  }
}

LorrDelayConfig default_delay_config(double p_delay, std::uint64_t seed) {
  LorrDelayConfig c;
  c.seed = seed;
  c.min_delay = 2;
  c.max_delay = 8;
  c.events = LorrDelayConfig::Events::Bernoulli;
  c.p_delay = p_delay;
  c.durations = LorrDelayConfig::Durations::Gaussian;
  c.gauss_mean_ratio = 0.5;
  c.gauss_std_ratio = 0.22;
  return c;
}

}  // namespace taut
