// MovingAI map and scenario files (Sturtevant, "Benchmarks for Grid-Based
// Pathfinding", 2012; https://movingai.com/benchmarks/formats.html).
#include "taut/io/movingai.hpp"

#include <charconv>
#include <cstdint>
#include <optional>
#include <string_view>

#include "taut/core/status.hpp"
#include "taut/io/memory_limit.hpp"
#include "taut/io/plan_file.hpp"
#include "text_file.hpp"

namespace taut {

using io_detail::input_error;
using io_detail::LineCursor;

namespace {

// Largest side and area we accept: CellId is 32-bit.
constexpr long long kMaxSide = 1 << 20;
constexpr long long kMaxCells = INT32_MAX;

std::string quoted(std::string_view s) {
  constexpr std::size_t kShown = 40;
  if (s.size() > kShown) return "'" + std::string(s.substr(0, kShown)) + "...'";
  return "'" + std::string(s) + "'";
}

template <typename T>
bool parse_number(std::string_view s, T& out) {
  const char* end = s.data() + s.size();
  auto [ptr, ec] = std::from_chars(s.data(), end, out);
  return ec == std::errc() && ptr == end;
}

bool is_free_char(char c) { return c == '.' || c == 'G' || c == 'E' || c == 'S'; }

// Reads a header line ("height 256"); returns the number.
int header_size(LineCursor& lines, std::string_view word, const std::string& source) {
  const auto line = lines.next();
  const int line_no = lines.line_no();
  const std::string expected = "expected '" + std::string(word) + " <number>'";
  if (!line) throw input_error(source, line_no, expected + ", file ends");
  const auto words = io_detail::split_words(*line);
  if (words.size() != 2 || words[0] != word)
    throw input_error(source, line_no, expected + ", got " + quoted(*line));
  long long value = 0;
  if (!parse_number(words[1], value))
    throw input_error(source, line_no, std::string(word) + " " + quoted(words[1]) + " is not a number");
  if (value <= 0)
    throw input_error(source, line_no, std::string(word) + " must be positive, got " + std::to_string(value));
  if (value > kMaxSide)
    throw input_error(source, line_no, std::string(word) + " " + std::to_string(value) + " is too large");
  return static_cast<int>(value);
}

void expect_line(LineCursor& lines, std::string_view text, const std::string& source) {
  const auto line = lines.next();
  const int line_no = lines.line_no();
  const std::string expected = "expected '" + std::string(text) + "'";
  if (!line) throw input_error(source, line_no, expected + ", file ends");
  if (io_detail::split_words(*line) != io_detail::split_words(text))
    throw input_error(source, line_no, expected + ", got " + quoted(*line));
}

}  // namespace

Grid parse_movingai_map(const std::string& text, const std::string& source) {
  LineCursor lines(text);
  if (lines.at_end())
    throw input_error(source, 1, "expected 'type octile', the file is empty");
  expect_line(lines, "type octile", source);
  const int height = header_size(lines, "height", source);
  const int width = header_size(lines, "width", source);
  const long long cells = static_cast<long long>(width) * height;
  const std::string size = std::to_string(width) + "x" + std::to_string(height);
  if (cells > kMaxCells) throw input_error(source, 3, "a " + size + " map is too large");
  // Refused before a row is read: the grid takes one byte per cell.
  check_memory(source, static_cast<std::uint64_t>(cells) * sizeof(std::uint8_t), "a " + size + " map");
  expect_line(lines, "map", source);

  // Rows are checked before the grid is allocated: a truncated file may
  // announce a huge map. Trailing blank lines are not rows: a file that ends
  // in them is truncated.
  std::vector<std::string_view> rows;
  rows.reserve(static_cast<std::size_t>(height));
  for (int y = 0; y < height; ++y) {
    const auto row = lines.next();
    const int line_no = lines.line_no();
    if (!row || (io_detail::is_blank(*row) && lines.rest_is_blank()))
      throw input_error(source, line_no, "expected row " + std::to_string(y + 1) + " of " +
                                             std::to_string(height) + ", file ends");
    if (row->size() != static_cast<std::size_t>(width))
      throw input_error(source, line_no, "row " + std::to_string(y + 1) + " has " +
                                             std::to_string(row->size()) + " characters, expected width " +
                                             std::to_string(width));
    rows.push_back(*row);
  }
  while (const auto line = lines.next())
    if (!io_detail::is_blank(*line))
      throw input_error(source, lines.line_no(), "more rows than the header's height " + std::to_string(height));
  Grid grid(width, height);
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x) grid.set_blocked(x, y, !is_free_char(rows[y][x]));
  grid.name = io_detail::base_name(source);
  return grid;
}

Grid read_movingai_map(const std::string& path) {
  return parse_movingai_map(io_detail::read_text_file(path), path);
}

std::string movingai_map_text(const Grid& grid) {
  std::string text = "type octile\nheight " + std::to_string(grid.height()) + "\nwidth " +
                     std::to_string(grid.width()) + "\nmap\n";
  text.reserve(text.size() + grid.size() + grid.height());
  for (int y = 0; y < grid.height(); ++y) {
    for (int x = 0; x < grid.width(); ++x) text += grid.free(x, y) ? '.' : '@';
    text += '\n';
  }
  return text;
}

void write_movingai_map(const Grid& grid, const std::string& path) {
  write_file_atomically(path, movingai_map_text(grid));
}

Scenario parse_scenario(const std::string& text, const std::string& source) {
  const auto lines = io_detail::split_lines(text);
  const auto header = lines.empty() ? std::vector<std::string_view>{}
                                    : io_detail::split_words(lines[0]);
  if (header.size() != 2 || header[0] != "version" || (header[1] != "1" && header[1] != "1.0"))
    throw input_error(source, 1, "expected 'version 1', got " +
                                     (lines.empty() ? std::string("an empty file") : quoted(lines[0])));

  static constexpr const char* kFields[] = {"bucket",  "map",    "width",  "height",        "start_x",
                                            "start_y", "goal_x", "goal_y", "optimal_length"};
  Scenario scen;
  scen.path = source;
  for (std::size_t i = 1; i < lines.size(); ++i) {
    const int line_no = static_cast<int>(i) + 1;
    const std::string_view line = lines[i];
    if (io_detail::is_blank(line)) continue;
    // Tab-separated as MovingAI writes it (a map name may hold spaces); any
    // whitespace otherwise.
    std::vector<std::string_view> fields;
    for (std::size_t b = 0;;) {
      const std::size_t e = line.find('\t', b);
      fields.push_back(line.substr(b, e == std::string_view::npos ? std::string_view::npos : e - b));
      if (e == std::string_view::npos) break;
      b = e + 1;
    }
    if (fields.size() != 9) fields = io_detail::split_words(line);
    if (fields.size() != 9)
      throw input_error(source, line_no, "expected 9 fields (bucket, map, width, height, start_x, "
                                         "start_y, goal_x, goal_y, optimal_length), got " +
                                             std::to_string(fields.size()));
    for (auto& f : fields) {
      const auto b = f.find_first_not_of(" \t");
      f = b == std::string_view::npos ? std::string_view{} : f.substr(b, f.find_last_not_of(" \t") - b + 1);
    }
    int ints[9] = {};
    for (int k : {0, 2, 3, 4, 5, 6, 7})
      if (!parse_number(fields[k], ints[k]))
        throw input_error(source, line_no, std::string(kFields[k]) + " " + quoted(fields[k]) +
                                               " is not an integer");
    ScenarioEntry e;
    if (!parse_number(fields[8], e.optimal_length))
      throw input_error(source, line_no, std::string("optimal_length ") + quoted(fields[8]) +
                                             " is not a number");
    e.bucket = ints[0];
    e.map = std::string(fields[1]);
    e.width = ints[2];
    e.height = ints[3];
    e.start = {ints[4], ints[5]};
    e.goal = {ints[6], ints[7]};
    e.line = line_no;
    scen.entries.push_back(std::move(e));
  }
  return scen;
}

Scenario read_scenario(const std::string& path) {
  return parse_scenario(io_detail::read_text_file(path), path);
}

}  // namespace taut
