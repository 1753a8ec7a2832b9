#pragma once
// Random execution delays as the League of Robot Runners 2026 defines them
// (its `delayConfig`, see taut/io/lorr.hpp). Every execution tick:
//   - the event model picks, among the agents not delayed, those delayed
//     from this tick: `bernoulli` delays each with probability pDelay;
//     `poisson` draws a count k ~ Poisson(teamSize * pDelay) and delays
//     min(k, available) of them chosen uniformly at random;
//   - each gets a duration in [minDelay, maxDelay] ticks: `uniform` on the
//     integers, or `gaussian`, a normal draw of mean min + span * meanRatio
//     and deviation span * stdRatio, rounded and clamped (span = max - min).
// A taut step is one action, which LoRR executes in `agentCounter` ticks:
// LorrDelays runs that many ticks per step and holds an agent delayed for
// d ticks ceil(d / agentCounter) steps.
#include <cstdint>
#include <random>
#include <utility>
#include <vector>

#include "taut/core/export.hpp"
#include "taut/io/lorr.hpp"
#include "taut/runtime/delay_source.hpp"

namespace taut {

// The per-tick definition itself.
class TAUT_API LorrDelayTicks {
 public:
  LorrDelayTicks(const LorrDelayConfig& config, std::size_t team_size);
  // The delays that start at this tick, as (agent, duration in ticks), among
  // the agents whose remaining delay is 0 and (if given) `allowed[i]` is 1.
  // Advances the tick.
  std::vector<std::pair<std::int32_t, std::int32_t>> tick(const std::vector<std::uint8_t>* allowed = nullptr);
  // Ticks agent i is still delayed for, after the last tick().
  std::int32_t remaining(std::size_t i) const { return remaining_[i]; }

 private:
  std::int32_t duration();
  LorrDelayConfig config_;
  std::vector<std::int32_t> remaining_;
  std::mt19937_64 rng_;
};

// LoRR 2026 delays in taut steps.
class TAUT_API LorrDelays final : public DelaySource {
 public:
  LorrDelays(const LorrDelayConfig& config, std::size_t team_size, int ticks_per_step);
  void delays_at(std::int64_t step, const std::vector<std::uint8_t>& available,
                 std::vector<DelayEvent>& out) override;

 private:
  LorrDelayTicks ticks_;
  int ticks_per_step_;
};

// Fixed delays, e.g. from a file (read_delay_file in taut/io/floor_events.hpp), by step.
class TAUT_API ScheduledDelays final : public DelaySource {
 public:
  explicit ScheduledDelays(std::vector<DelayEvent> events);  // any order
  void delays_at(std::int64_t step, const std::vector<std::uint8_t>& available,
                 std::vector<DelayEvent>& out) override;

 private:
  std::vector<DelayEvent> events_;  // sorted by step
  std::size_t next_ = 0;
};

// The delay model taut uses for a problem with no `delayConfig` when the user
// asks for delays (`--delay-prob P`): the durations of LoRR 2026's warehouse
// example (gaussian in [2, 8] ticks, mean ratio 0.5, deviation ratio 0.22),
// bernoulli events of probability P, one tick per step.
TAUT_API LorrDelayConfig default_delay_config(double p_delay, std::uint64_t seed);

}  // namespace taut
