#pragma once
// taut run's flags for what happens on the floor: delays (`--delays`,
// `--delay-prob`) and events (`--events`: closed aisles, breakdowns).
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "taut/core/floor_event.hpp"
#include "taut/core/grid.hpp"
#include "taut/io/lorr.hpp"
#include "taut/runtime/delay_source.hpp"

namespace taut::cli {

struct ExecutionFlags {
  std::string delays;               // "", "lorr", "none" or a delay file
  std::optional<double> delay_prob;
  std::string events;
  bool compare_no_delays = false;
};

void add_execution_flags(CLI::App* cmd, ExecutionFlags& flags);

struct Execution {
  std::unique_ptr<DelaySource> delays;  // null: none
  std::vector<FloorEvent> events;
  std::string said;                     // "LoRR 2026 delays (poisson, ...)" for the summary, or ""
};

// What the flags and the problem ask for. The problem's `delayConfig` applies
// unless `--delays none`; `--delay-prob P` sets its pDelay, or asks for
// default_delay_config(P) where the problem has none. Usage errors (33)
// for flags that contradict each other; input errors (30) from the files.
Execution make_execution(const ExecutionFlags& flags, const std::optional<LorrProblem>& problem, const Grid& grid,
                         std::size_t agents, std::uint64_t seed);

}  // namespace taut::cli
