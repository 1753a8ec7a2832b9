#include "execution_flags.hpp"

#include <cmath>
#include <sstream>

#include "taut/core/status.hpp"
#include "taut/io/floor_events.hpp"
#include "taut/runtime/lorr_delays.hpp"

namespace taut::cli {

void add_execution_flags(CLI::App* cmd, ExecutionFlags& f) {
  cmd->add_option("--delays", f.delays,
                  "lorr (the problem's delayConfig; the default when it has one), none, or a file of "
                  "'STEP AGENT DURATION' lines");
  cmd->add_option("--delay-prob", f.delay_prob,
                  "delay probability per agent and tick (LoRR's pDelay), in [0, 1]: replaces the problem's, or "
                  "adds LoRR 2026's warehouse delay durations to a problem without delays");
  cmd->add_option("--events", f.events,
                  "floor events: lines 'STEP block X Y [W H]', 'STEP unblock X Y [W H]', 'STEP fail AGENT [DURATION]'");
  cmd->add_flag("--compare-no-delays", f.compare_no_delays,
                "run the same seed again without delays and say what the delays cost");
}

namespace {

[[noreturn]] void usage(const std::string& m) { throw Error(Code::UsageError, "run: " + m); }

std::string describe(const LorrDelayConfig& c, int ticks) {
  std::ostringstream s;
  s << (c.events == LorrDelayConfig::Events::Poisson ? "poisson" : "bernoulli") << " events, pDelay " << c.p_delay
    << ", " << (c.durations == LorrDelayConfig::Durations::Gaussian ? "gaussian" : "uniform") << " durations "
    << c.min_delay << "-" << c.max_delay << " ticks";
  if (ticks > 1) s << ", " << ticks << " ticks a step";
  return s.str();
}

}  // namespace

Execution make_execution(const ExecutionFlags& f, const std::optional<LorrProblem>& problem, const Grid& grid,
                         std::size_t agents, std::uint64_t seed) {
  Execution e;
  if (f.delay_prob && !(*f.delay_prob >= 0.0 && *f.delay_prob <= 1.0))
    usage("--delay-prob " + std::to_string(*f.delay_prob) + ": must be in [0, 1]");
  const bool has_config = problem && problem->delays;
  if (f.delays == "none") {
    if (f.delay_prob) usage("--delay-prob with --delays none: give one of them");
  } else if (f.delays == "lorr" || f.delays.empty()) {
    if (f.delays == "lorr" && !has_config && !f.delay_prob)
      usage("--delays lorr: the problem has no delayConfig (give --delay-prob P for LoRR's default durations)");
    if (has_config || f.delay_prob) {
      LorrDelayConfig c = has_config ? *problem->delays : default_delay_config(*f.delay_prob, seed);
      if (f.delay_prob) c.p_delay = *f.delay_prob;
      const int ticks = has_config ? problem->agent_counter : 1;
      e.said = (has_config ? "LoRR 2026 delays: " : "delays (LoRR 2026 durations): ") + describe(c, ticks);
      e.delays = std::make_unique<LorrDelays>(c, agents, ticks);
    }
  } else {
    if (f.delay_prob) usage("--delay-prob with a delay file: the file says when delays happen");
    e.delays = std::make_unique<ScheduledDelays>(read_delay_file(f.delays, agents));
    e.said = "delays from " + f.delays;
  }
  if (f.compare_no_delays && !e.delays) usage("--compare-no-delays: this run has no delays to compare");
  if (!f.events.empty()) e.events = read_floor_events(f.events, grid, agents);
  return e;
}

}  // namespace taut::cli
