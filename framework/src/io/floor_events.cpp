#include "taut/io/floor_events.hpp"

#include <charconv>
#include <limits>

#include "text_file.hpp"

namespace taut {

namespace {

using io_detail::input_error;

// The words of each line with its comment cut, for the line's number.
template <class F>
void for_each_line(const std::string& path, F&& f) {
  const std::string text = io_detail::read_text_file(path);
  io_detail::LineCursor cursor(text);
  while (const auto line = cursor.next()) {
    std::string_view l = *line;
    if (const std::size_t hash = l.find('#'); hash != std::string_view::npos) l = l.substr(0, hash);
    const auto words = io_detail::split_words(l);
    if (!words.empty()) f(cursor.line_no(), words);
  }
}

long long number(const std::string& path, int line, std::string_view word, const char* what, long long lo,
                 long long hi) {
  long long v = 0;
  auto [p, ec] = std::from_chars(word.data(), word.data() + word.size(), v);
  if (ec == std::errc::result_out_of_range || (ec == std::errc() && p == word.data() + word.size() && (v < lo || v > hi)))
    throw input_error(path, line, std::string(what) + " " + std::string(word) + " is out of range [" +
                                      std::to_string(lo) + ", " + std::to_string(hi) + "]");
  if (ec != std::errc() || p != word.data() + word.size())
    throw input_error(path, line, std::string(what) + " '" + std::string(word) + "' is not a whole number");
  return v;
}

constexpr long long kMaxStep = std::numeric_limits<std::int64_t>::max() / 4;
constexpr long long kMaxDuration = std::numeric_limits<std::int32_t>::max();

}  // namespace

std::vector<FloorEvent> read_floor_events(const std::string& path, const Grid& grid, std::size_t agents) {
  std::vector<FloorEvent> events;
  for_each_line(path, [&](int line, const std::vector<std::string_view>& w) {
    if (w.size() < 2) throw input_error(path, line, "expected 'STEP block|unblock|fail ...'");
    FloorEvent e;
    e.line = line;
    e.step = number(path, line, w[0], "step", 0, kMaxStep);
    if (w[1] == "block" || w[1] == "unblock") {
      e.kind = w[1] == "block" ? FloorEvent::Kind::Block : FloorEvent::Kind::Unblock;
      if (w.size() != 4 && w.size() != 6)
        throw input_error(path, line, std::string(w[1]) + " takes X Y or X Y W H");
      e.x = int(number(path, line, w[2], "column", 0, grid.width() - 1));
      e.y = int(number(path, line, w[3], "row", 0, grid.height() - 1));
      if (w.size() == 6) {
        e.w = int(number(path, line, w[4], "width", 1, grid.width() - e.x));
        e.h = int(number(path, line, w[5], "height", 1, grid.height() - e.y));
      }
    } else if (w[1] == "fail") {
      e.kind = FloorEvent::Kind::Fail;
      if (w.size() != 3 && w.size() != 4) throw input_error(path, line, "fail takes AGENT or AGENT DURATION");
      if (agents == 0) throw input_error(path, line, "fail: the run has no agents");
      e.agent = std::int32_t(number(path, line, w[2], "agent", 0, (long long)agents - 1));
      if (w.size() == 4) e.duration = std::int32_t(number(path, line, w[3], "duration", 1, kMaxDuration));
    } else {
      throw input_error(path, line, "unknown event '" + std::string(w[1]) + "' (block, unblock or fail)");
    }
    events.push_back(e);
  });
  return events;
}

std::vector<DelayEvent> read_delay_file(const std::string& path, std::size_t agents) {
  std::vector<DelayEvent> delays;
  for_each_line(path, [&](int line, const std::vector<std::string_view>& w) {
    if (w.size() != 3) throw input_error(path, line, "expected 'STEP AGENT DURATION'");
    if (agents == 0) throw input_error(path, line, "the run has no agents");
    DelayEvent d;
    d.step = number(path, line, w[0], "step", 0, kMaxStep);
    d.agent = std::int32_t(number(path, line, w[1], "agent", 0, (long long)agents - 1));
    d.duration = std::int32_t(number(path, line, w[2], "duration", 1, kMaxDuration));
    delays.push_back(d);
  });
  return delays;
}

}  // namespace taut
