#include "taut/io/timed_tasks.hpp"

#include <algorithm>
#include <charconv>

#include "taut/core/status.hpp"
#include "text_file.hpp"

namespace taut {

namespace {

bool to_int(std::string_view s, long long& v) {
  auto [p, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  return !s.empty() && ec == std::errc() && p == s.data() + s.size();
}

}  // namespace

std::vector<Task> read_timed_tasks(const std::string& path, const Grid& grid) {
  using io_detail::input_error;
  const std::string text = io_detail::read_text_file(path);
  const auto lines = io_detail::split_lines(text);
  std::vector<Task> tasks;
  for (std::size_t k = 0; k < lines.size(); ++k) {
    const int line = int(k) + 1;
    std::string_view l = lines[k];
    if (const std::size_t hash = l.find('#'); hash != std::string_view::npos) l = l.substr(0, hash);
    const auto words = io_detail::split_words(l);
    if (words.empty()) continue;
    long long step = 0;
    if (!to_int(words[0], step)) throw input_error(path, line, "'" + std::string(words[0]) + "' is not a release step");
    if (step < 0) throw input_error(path, line, "release step " + std::to_string(step) + " is negative");
    Task t;
    t.release_step = step;
    for (std::size_t w = 1; w < words.size(); ++w) {
      const std::string_view cell = words[w];
      const std::size_t comma = cell.find(',');
      long long x = 0, y = 0;
      if (comma == std::string_view::npos || !to_int(cell.substr(0, comma), x) ||
          !to_int(cell.substr(comma + 1), y))
        throw input_error(path, line, "'" + std::string(cell) + "' is not a cell \"column,row\"");
      // On the full-width values: 2^32 + 1 must not become 1.
      if (x < 0 || y < 0 || x >= grid.width() || y >= grid.height())
        throw input_error(path, line, "cell (" + std::to_string(x) + ", " + std::to_string(y) + ") is outside the " +
                                          std::to_string(grid.width()) + "x" + std::to_string(grid.height()) + " map");
      if (grid.blocked(int(x), int(y)))
        throw input_error(path, line, "cell (" + std::to_string(x) + ", " + std::to_string(y) + ") is on an obstacle");
      t.errands.push_back(grid.id(int(x), int(y)));
    }
    if (t.errands.empty()) throw input_error(path, line, "a task with no errands");
    tasks.push_back(std::move(t));
  }
  if (tasks.empty()) throw input_error(path, std::max<int>(1, int(lines.size())), "the task file lists no task");
  std::stable_sort(tasks.begin(), tasks.end(),
                   [](const Task& a, const Task& b) { return a.release_step < b.release_step; });
  for (std::size_t i = 0; i < tasks.size(); ++i) tasks[i].id = std::int64_t(i);
  return tasks;
}

}  // namespace taut
