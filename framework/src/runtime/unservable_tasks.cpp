#include "unservable_tasks.hpp"

#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/spdlog.h>

#include "taut/io/instance.hpp"

namespace taut {

std::size_t count_unservable_tasks(const Grid& grid, const std::vector<CellId>& starts,
                                   const std::vector<Task>& tasks) {
  if (starts.empty()) return 0;
  const std::vector<int> region = connected_components(grid, 8);
  std::vector<char> staffed(grid.size(), 0);  // indexed by region number
  for (const CellId s : starts)
    if (grid.free(s)) staffed[std::size_t(region[std::size_t(s)])] = 1;
  std::size_t count = 0;
  for (const Task& t : tasks) {
    bool servable = !t.errands.empty() && grid.free(t.errands.front());
    const int r = servable ? region[std::size_t(t.errands.front())] : -1;
    for (const CellId e : t.errands) servable = servable && grid.free(e) && region[std::size_t(e)] == r;
    count += !(servable && staffed[std::size_t(r)]);
  }
  return count;
}

void warn_unservable_tasks(const Grid& grid, const std::vector<CellId>& starts, const std::vector<Task>& tasks,
                           const std::string& file) {
  const std::size_t n = count_unservable_tasks(grid, starts, tasks);
  if (n == 0) return;
  // On stderr, like the stages' logs, so that stdout keeps the run's report.
  static const auto log = std::make_shared<spdlog::logger>(
      "tasks", std::make_shared<spdlog::sinks::stderr_color_sink_mt>());
  log->set_pattern("[%n] %l: %v");
  log->warn("{}: {} of {} tasks have an errand that no agent can reach (a part of the map cut off from "
            "every start); they will never be finished",
            file, n, tasks.size());
}

}  // namespace taut
