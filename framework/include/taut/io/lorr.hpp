#pragma once
// League of Robot Runners (2024) lifelong problems: a JSON problem file
// naming the map, agents and task files (paths relative to the JSON), the
// team size and numTasksReveal; an agents file (optional `#` comment line,
// a count, one linear location row * width + col per line); a task file (the
// same header, then one task per line: comma-separated locations in visiting
// order). The 2026 edition adds `delayConfig`, `agentSize`, `agentCounter`
// and `version` (all read; see LorrProblem). Errors throw taut::Error(InputError) with "file:line: message".
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "taut/core/grid.hpp"
#include "taut/plugin/task.hpp"

namespace taut {

// LoRR 2026's `delayConfig`: random execution delays, sampled every
// execution tick (taut/runtime/lorr_delays.hpp holds the sampler).
struct LorrDelayConfig {
  enum class Events { Bernoulli, Poisson };
  enum class Durations { Uniform, Gaussian };
  std::uint64_t seed = 0;
  int min_delay = 1, max_delay = 1;  // ticks, 1 <= min <= max
  Events events = Events::Bernoulli;
  double p_delay = 0.0;              // in [0, 1]
  Durations durations = Durations::Uniform;
  double gauss_mean_ratio = 0.5;     // in [0, 1]
  double gauss_std_ratio = 0.0;      // >= 0
};

struct LorrProblem {
  std::string path;
  int team_size_line = 1;  // where teamSize stands in `path`, for messages
  std::string map_file, agent_file, task_file;  // resolved against the JSON's folder
  int team_size = 0;
  double num_tasks_reveal = 1.0;
  // 2026 fields. agentSize: the side of the robot's safety square in cells
  // (taut's robots are disks of radius r < 1/2 inside one cell; a square of
  // more than one cell is refused). agentCounter: execution ticks per action;
  // taut's step is one action, so delays sampled per tick are converted.
  double agent_size = 1.0;
  int agent_counter = 1;  // 1 when the field is absent (a 2024 problem)
  std::optional<LorrDelayConfig> delays;
  std::string version;    // "2026 LoRR", informational
  // Things said once about fields taut reads but models differently.
  std::vector<std::string> notes;
};

TAUT_API LorrProblem read_lorr_problem(const std::string& path);
// The starts: `count` distinct free cells of `grid`.
TAUT_API std::vector<CellId> read_lorr_agents(const std::string& path, const Grid& grid);
// The first teamSize starts of the problem's agents file; an agents file
// listing fewer is an error naming teamSize in the problem file.
TAUT_API std::vector<CellId> read_lorr_starts(const LorrProblem& problem, const Grid& grid);
// Every task of the file, in file order (release_step 0, ids in order); an
// empty location, as in "5,,6" or "5,6,", is an error.
TAUT_API std::vector<Task> read_lorr_tasks(const std::string& path, const Grid& grid);

}  // namespace taut
