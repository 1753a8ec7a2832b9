#include "json_scan.hpp"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <set>

#include "taut/core/status.hpp"

namespace taut::io_detail {

namespace {

struct Frame {
  bool object = false;
  bool expect_key = true;       // object: the next string is a key
  std::size_t index = 0;        // array: the current element
  std::string key;              // object: the current key
  std::set<std::string> keys;   // object: every key so far
};

// Walks the text; `on_value(offset, frames)` sees every value as it starts
// and returns false to stop. Throws through `fail(offset, why)`.
template <class OnValue, class Fail>
void scan(const std::string& text, std::size_t max_depth, OnValue&& on_value, Fail&& fail) {
  std::vector<Frame> frames;
  const std::size_t n = text.size();
  auto value_starts = [&](std::size_t at) { return on_value(at, frames); };
  for (std::size_t i = 0; i < n;) {
    const char c = text[i];
    if (c == '"') {
      const std::size_t start = i++;
      while (i < n && text[i] != '"') i += text[i] == '\\' ? 2 : 1;
      const std::size_t end = std::min(i, n);
      ++i;
      if (!frames.empty() && frames.back().object && frames.back().expect_key) {
        Frame& f = frames.back();
        f.key = text.substr(start + 1, end - start - 1);
        f.expect_key = false;
        if (!f.keys.insert(f.key).second) {
          std::string shown = f.key.size() > 40 ? f.key.substr(0, 40) + "..." : f.key;
          fail(start, "key \"" + shown + "\" appears twice in one object");
        }
      } else if (!value_starts(start)) {
        return;
      }
    } else if (c == '{' || c == '[') {
      if (!value_starts(i)) return;
      if (frames.size() >= max_depth)
        fail(i, "nested deeper than " + std::to_string(max_depth) + " levels");
      frames.push_back({});
      frames.back().object = c == '{';
      ++i;
    } else if (c == '}' || c == ']') {
      if (!frames.empty()) frames.pop_back();
      ++i;
    } else if (c == ',') {
      if (!frames.empty()) {
        if (frames.back().object) frames.back().expect_key = true;
        else ++frames.back().index;
      }
      ++i;
    } else if (c == '-' || (c >= '0' && c <= '9')) {
      const std::size_t start = i;
      while (i < n && (std::isdigit(static_cast<unsigned char>(text[i])) || text[i] == '-' ||
                       text[i] == '+' || text[i] == '.' || text[i] == 'e' || text[i] == 'E'))
        ++i;
      if (!value_starts(start)) return;
      const std::string number = text.substr(start, i - start);
      errno = 0;
      const double v = std::strtod(number.c_str(), nullptr);
      if (std::isinf(v)) {
        const std::string shown = number.size() > 40 ? number.substr(0, 40) + "..." : number;
        fail(start, "number " + shown + " is out of range");
      }
    } else if (c == 't' || c == 'f' || c == 'n') {
      if (!value_starts(i)) return;
      while (i < n && std::isalpha(static_cast<unsigned char>(text[i]))) ++i;
    } else {
      ++i;  // whitespace, ':' and anything the parser will report
    }
  }
}

}  // namespace

std::string json_syntax_error(const std::string& text, std::size_t byte, const std::string& what,
                              std::size_t first_line) {
  const std::size_t offset = std::min<std::size_t>(byte == 0 ? 0 : byte - 1, text.size());
  const TextPosition at = position_of(text, offset);
  std::string reason = what;
  if (const auto p = reason.find("parse error"); p != std::string::npos)
    if (const auto colon = reason.find(": ", p); colon != std::string::npos) reason.erase(0, colon + 2);
  if (reason.rfind("syntax error ", 0) == 0) reason.erase(0, 13);  // "while parsing value - ..."
  return std::to_string(at.line + first_line - 1) + ":" + std::to_string(at.column) + ": invalid JSON " + reason;
}

TextPosition position_of(const std::string& text, std::size_t offset) {
  TextPosition p;
  std::size_t line_start = 0;
  offset = std::min(offset, text.size());
  for (std::size_t i = 0; i < offset; ++i)
    if (text[i] == '\n') ++p.line, line_start = i + 1;
  p.column = offset - line_start + 1;
  return p;
}

void check_json_text(const std::string& text, const std::string& file, std::size_t max_depth) {
  scan(
      text, max_depth, [](std::size_t, const std::vector<Frame>&) { return true; },
      [&](std::size_t at, const std::string& why) {
        const TextPosition p = position_of(text, at);
        throw Error(Code::InputError,
                    file + ":" + std::to_string(p.line) + ":" + std::to_string(p.column) + ": " + why);
      });
}

std::optional<TextPosition> locate_json_value(const std::string& text,
                                              const std::vector<std::string>& path) {
  std::optional<std::size_t> found;
  auto matches = [&](const std::vector<Frame>& frames) {
    if (frames.size() != path.size()) return false;
    for (std::size_t k = 0; k < frames.size(); ++k) {
      const Frame& f = frames[k];
      if (f.object ? f.key != path[k] : std::to_string(f.index) != path[k]) return false;
    }
    return true;
  };
  try {
    scan(
        text, std::size_t(-1),
        [&](std::size_t at, const std::vector<Frame>& frames) {
          if (!matches(frames)) return true;
          found = at;
          return false;
        },
        [](std::size_t, const std::string&) { throw 0; });
  } catch (int) {
    // a problem check_json_text reports; no position for this value
  }
  if (!found) return std::nullopt;
  return position_of(text, *found);
}

std::vector<std::string> split_json_path(const std::string& where) {
  std::vector<std::string> parts;
  std::string cur;
  for (char c : where) {
    if (c == '.' || c == '[' || c == ']') {
      if (!cur.empty()) parts.push_back(cur);
      cur.clear();
    } else {
      cur += c;
    }
  }
  if (!cur.empty()) parts.push_back(cur);
  return parts;
}

}  // namespace taut::io_detail
