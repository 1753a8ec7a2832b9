#pragma once
// Private helpers of the file readers: whole-file reads and line splitting
// that accepts LF and CRLF endings and a missing final newline.
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "taut/core/status.hpp"
#include "taut/io/input_file.hpp"
#include "taut/io/memory_limit.hpp"

namespace taut::io_detail {

// Every input reader goes through taut::read_input_file (regular files only,
// the memory limit, the cancel flag).
inline std::string read_text_file(const std::string& path) { return read_input_file(path, Code::InputError); }

inline bool is_blank(std::string_view line) {
  return line.find_first_not_of(" \t\r") == std::string_view::npos;
}

// The lines of a text one at a time (LF or CRLF, a final newline does not
// start a line, a UTF-8 byte order mark is dropped), so that a map's header is
// checked before anything proportional to the file is allocated.
class LineCursor {
 public:
  explicit LineCursor(std::string_view text) : text_(text) {
    if (text_.substr(0, 3) == "\xEF\xBB\xBF") text_.remove_prefix(3);
  }
  // The next line, or nullopt at the end; line_no() is then its number.
  std::optional<std::string_view> next() {
    ++line_no_;
    if (pos_ >= text_.size()) return std::nullopt;
    std::size_t end = text_.find('\n', pos_);
    if (end == std::string_view::npos) end = text_.size();
    std::string_view line = text_.substr(pos_, end - pos_);
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    pos_ = end + 1;
    return line;
  }
  int line_no() const { return line_no_; }
  // True if everything after the current line is blank.
  bool rest_is_blank() const { return text_.find_first_not_of(" \t\r\n", pos_) == std::string_view::npos; }
  bool at_end() const { return pos_ >= text_.size(); }

 private:
  std::string_view text_;
  std::size_t pos_ = 0;
  int line_no_ = 0;
};

// Lines without their terminators; a final newline does not start a line.
// A UTF-8 byte order mark at the start is dropped.
inline std::vector<std::string_view> split_lines(std::string_view text) {
  std::vector<std::string_view> lines;
  for (LineCursor cursor(text); const auto line = cursor.next();) lines.push_back(*line);
  return lines;
}

// Whitespace-separated words of a line.
inline std::vector<std::string_view> split_words(std::string_view line) {
  std::vector<std::string_view> words;
  std::size_t i = 0;
  while (true) {
    i = line.find_first_not_of(" \t\r", i);
    if (i == std::string_view::npos) break;
    std::size_t j = line.find_first_of(" \t\r", i);
    if (j == std::string_view::npos) j = line.size();
    words.push_back(line.substr(i, j - i));
    i = j;
  }
  return words;
}

inline std::string base_name(const std::string& path) {
  return std::filesystem::path(path).filename().string();
}

// The line of `text` holding the first occurrence of the last '...'-quoted
// part of `message` (the JSON library names an out-of-range number so), or 1.
inline int line_of_quoted(std::string_view text, const std::string& message) {
  const std::size_t close = message.rfind('\'');
  if (close == std::string::npos || close == 0) return 1;
  const std::size_t open = message.rfind('\'', close - 1);
  if (open == std::string::npos) return 1;
  const std::size_t at = text.find(std::string_view(message).substr(open + 1, close - open - 1));
  if (at == std::string_view::npos) return 1;
  int line = 1;
  for (std::size_t i = 0; i < at; ++i) line += text[i] == '\n';
  return line;
}

// "file:line: what"
inline Error input_error(const std::string& file, int line, const std::string& what) {
  return Error(Code::InputError, file + ":" + std::to_string(line) + ": " + what);
}

}  // namespace taut::io_detail
