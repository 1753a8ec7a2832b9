#pragma once
// Delays: where a robot is held up while it executes its plan (a slow pick,
// a person in the way, a wheel slipping). A delayed agent holds its position
// for the delay's duration; the execution layer keeps everyone else safe.
// taut ships LoRR 2026's random model (taut/runtime/lorr_delays.hpp) and a
// file of fixed delays; a user can plug in their own.
#include <cstdint>
#include <vector>

namespace taut {

struct DelayEvent {
  std::int64_t step = 0;       // the first step the agent is held (time step .. step+duration)
  std::int32_t agent = 0;
  std::int32_t duration = 0;   // steps held, >= 1
};

class DelaySource {
 public:
  virtual ~DelaySource() = default;
  // Appends to `out` the delays that start at `step`. Called once for every
  // executed step, in order from 0. `available[i]` is 1 for an agent that is
  // neither delayed nor broken down at `step`: only those may get a delay.
  // A function of the source's seed and the calls' arguments (deterministic).
  virtual void delays_at(std::int64_t step, const std::vector<std::uint8_t>& available,
                         std::vector<DelayEvent>& out) = 0;
};

}  // namespace taut
