#pragma once
// League of Robot Runners (2024) lifelong problems: a JSON problem file
// naming the map, agents and task files (paths relative to the JSON), the
// team size and numTasksReveal; an agents file (optional `#` comment line,
// a count, one linear location row * width + col per line); a task file (the
// same header, then one task per line: comma-separated locations in visiting
// order). Errors throw taut::Error(InputError) with "file:line: message".
#include <string>
#include <vector>

#include "taut/core/grid.hpp"
#include "taut/plugin/task.hpp"

namespace taut {

struct LorrProblem {
  std::string path;
  int team_size_line = 1;  // where teamSize stands in `path`, for messages
  std::string map_file, agent_file, task_file;  // resolved against the JSON's folder
  int team_size = 0;
  double num_tasks_reveal = 1.0;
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
