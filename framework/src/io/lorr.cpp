#include "taut/io/lorr.hpp"

#include <charconv>
#include <filesystem>
#include <limits>
#include <unordered_map>

#include <nlohmann/json.hpp>

#include "taut/core/status.hpp"
#include "lorr_2026.hpp"
#include "text_file.hpp"
#include "json_scan.hpp"

namespace taut {

namespace {

using io_detail::input_error;

constexpr std::size_t kMaxDepth = 16;  // a problem file is one flat object
constexpr std::int64_t kMaxTeamSize = std::numeric_limits<int>::max();
constexpr double kMaxTasksReveal = 1000.0;  // tasks revealed per agent

// Line (1-based) of the first `"key"` in the text, else 1.
int line_of_key(const std::string& text, const std::string& key) {
  const std::size_t at = text.find("\"" + key + "\"");
  if (at == std::string::npos) return 1;
  return 1 + int(std::count(text.begin(), text.begin() + std::ptrdiff_t(at), '\n'));
}

bool parse_int(std::string_view s, long long& v) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t')) s.remove_suffix(1);
  if (s.empty()) return false;
  auto [p, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  return ec == std::errc() && p == s.data() + s.size();
}

// The header of agents and task files: an optional '#' line, then a count.
// Returns the index of the first data line; `count` the declared count.
std::size_t read_header(const std::string& path, const std::vector<std::string_view>& lines,
                        long long& count) {
  std::size_t k = 0;
  while (k < lines.size() && (io_detail::is_blank(lines[k]) || lines[k].front() == '#')) ++k;
  if (k == lines.size()) throw input_error(path, std::max(1, int(k)), "empty file: expected a count line");
  if (!parse_int(lines[k], count) || count < 0)
    throw input_error(path, int(k) + 1, "expected the number of entries, got '" + std::string(lines[k]) + "'");
  return k + 1;
}

CellId location(const std::string& path, int line, std::string_view word, const Grid& grid) {
  long long v = 0;
  if (!parse_int(word, v)) throw input_error(path, line, "'" + std::string(word) + "' is not a location");
  if (v < 0 || v >= static_cast<long long>(grid.size()))
    throw input_error(path, line, "location " + std::to_string(v) + " is outside the " +
                                      std::to_string(grid.width()) + "x" + std::to_string(grid.height()) + " map");
  const CellId c = CellId(v);
  if (!grid.free(c))
    throw input_error(path, line, "location " + std::to_string(v) + " (column " + std::to_string(grid.x_of(c)) +
                                      ", row " + std::to_string(grid.y_of(c)) + ") is on an obstacle");
  return c;
}

}  // namespace

LorrProblem read_lorr_problem(const std::string& path) {
  const std::string text = io_detail::read_text_file(path);
  // Duplicate keys (the parser would keep the last), nesting and numbers
  // beyond a double are refused with file:line:col first.
  io_detail::check_json_text(text, path, kMaxDepth);
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(text);
  } catch (const nlohmann::json::parse_error& e) {
    const std::size_t at = std::min<std::size_t>(e.byte, text.size());
    const int line = 1 + int(std::count(text.begin(), text.begin() + std::ptrdiff_t(at), '\n'));
    throw input_error(path, line, "not valid JSON");
  } catch (const nlohmann::json::exception& e) {  // a number beyond any number type
    throw input_error(path, io_detail::line_of_quoted(text, e.what()), "not valid JSON: a number out of range");
  }
  if (!j.is_object()) throw input_error(path, 1, "expected a JSON object");
  auto field = [&](const char* key, bool (nlohmann::json::*is)() const, const char* type) -> const nlohmann::json& {
    if (!j.contains(key)) throw input_error(path, 1, std::string("missing field \"") + key + "\"");
    const nlohmann::json& v = j.at(key);
    if (!(v.*is)())
      throw input_error(path, line_of_key(text, key), std::string("field \"") + key + "\" must be " + type);
    return v;
  };
  LorrProblem p;
  p.path = path;
  const std::filesystem::path base = std::filesystem::path(path).parent_path();
  auto resolve = [&](const std::string& f) { return (base / f).lexically_normal().string(); };
  p.map_file = resolve(field("mapFile", &nlohmann::json::is_string, "a string").get<std::string>());
  p.agent_file = resolve(field("agentFile", &nlohmann::json::is_string, "a string").get<std::string>());
  p.task_file = resolve(field("taskFile", &nlohmann::json::is_string, "a string").get<std::string>());
  // Checked on the full-width value, then narrowed.
  const nlohmann::json& team = field("teamSize", &nlohmann::json::is_number_integer, "an integer");
  p.team_size_line = line_of_key(text, "teamSize");
  const bool too_large = team.is_number_unsigned() ? team.get<std::uint64_t>() > std::uint64_t(kMaxTeamSize)
                                                   : team.get<std::int64_t>() > kMaxTeamSize;
  if (too_large || (!team.is_number_unsigned() && team.get<std::int64_t>() <= 0))
    throw input_error(path, p.team_size_line,
                      "teamSize " + team.dump() + " must be in [1, " + std::to_string(kMaxTeamSize) + "]");
  p.team_size = int(team.get<std::int64_t>());
  // numTasksReveal x teamSize tasks are revealed at once: bounded.
  if (field("numTasksReveal", &nlohmann::json::is_number, "a number").get<double>() > kMaxTasksReveal)
    throw input_error(path, line_of_key(text, "numTasksReveal"),
                      "numTasksReveal must be at most " + std::to_string(int(kMaxTasksReveal)));
  p.num_tasks_reveal = field("numTasksReveal", &nlohmann::json::is_number, "a number").get<double>();
  if (!(p.num_tasks_reveal > 0.0))
    throw input_error(path, line_of_key(text, "numTasksReveal"), "numTasksReveal must be positive");
  io_detail::read_lorr_2026_fields(j, text, path, p);
  return p;
}

std::vector<CellId> read_lorr_agents(const std::string& path, const Grid& grid) {
  const std::string text = io_detail::read_text_file(path);
  const auto lines = io_detail::split_lines(text);
  long long count = 0;
  std::size_t k = read_header(path, lines, count);
  std::vector<CellId> starts;
  std::unordered_map<CellId, int> seen;
  for (; k < lines.size(); ++k) {
    if (io_detail::is_blank(lines[k])) continue;
    const int line = int(k) + 1;
    const CellId c = location(path, line, lines[k], grid);
    auto [it, fresh] = seen.emplace(c, line);
    if (!fresh)
      throw input_error(path, line, "two agents start on location " + std::to_string(c) + " (also line " +
                                        std::to_string(it->second) + ")");
    starts.push_back(c);
  }
  if (static_cast<long long>(starts.size()) != count)
    throw input_error(path, int(lines.size()), "the file declares " + std::to_string(count) + " agents but lists " +
                                                   std::to_string(starts.size()));
  return starts;
}

std::vector<CellId> read_lorr_starts(const LorrProblem& problem, const Grid& grid) {
  std::vector<CellId> starts = read_lorr_agents(problem.agent_file, grid);
  if (starts.size() < std::size_t(problem.team_size))
    throw input_error(problem.path, problem.team_size_line,
                      "teamSize " + std::to_string(problem.team_size) + " but the agents file " +
                          io_detail::base_name(problem.agent_file) + " lists " + std::to_string(starts.size()) +
                          " agents");
  starts.resize(std::size_t(problem.team_size));
  return starts;
}

std::vector<Task> read_lorr_tasks(const std::string& path, const Grid& grid) {
  const std::string text = io_detail::read_text_file(path);
  const auto lines = io_detail::split_lines(text);
  long long count = 0;
  std::size_t k = read_header(path, lines, count);
  std::vector<Task> tasks;
  for (; k < lines.size(); ++k) {
    if (io_detail::is_blank(lines[k])) continue;
    const int line = int(k) + 1;
    Task t;
    t.id = std::int64_t(tasks.size());
    std::string_view rest = lines[k];
    while (true) {
      const std::size_t comma = rest.find(',');
      const std::string_view word = rest.substr(0, comma);
      if (io_detail::is_blank(word))
        throw input_error(path, line, "an empty location in '" + std::string(lines[k]) +
                                          "' (locations are separated by single commas)");
      t.errands.push_back(location(path, line, word, grid));
      if (comma == std::string_view::npos) break;
      rest.remove_prefix(comma + 1);
    }
    tasks.push_back(std::move(t));
  }
  if (tasks.empty()) throw input_error(path, int(lines.size()), "the task file lists no task");
  if (static_cast<long long>(tasks.size()) != count)
    throw input_error(path, int(lines.size()), "the file declares " + std::to_string(count) + " tasks but lists " +
                                                   std::to_string(tasks.size()));
  return tasks;
}

}  // namespace taut
