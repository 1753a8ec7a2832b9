#pragma once
// Private helpers of the file readers: whole-file reads and line splitting
// that accepts LF and CRLF endings and a missing final newline.
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <string_view>
#include <vector>

#include "taut/core/status.hpp"

namespace taut::io_detail {

inline std::string read_text_file(const std::string& path) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec))
    throw Error(Code::InputError, path + ": cannot open: is a directory");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error(Code::InputError, path + ": cannot open: " + std::strerror(errno));
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) throw Error(Code::InputError, path + ": cannot read");
  return std::move(text).str();
}

// Lines without their terminators; a final newline does not start a line.
// A UTF-8 byte order mark at the start is dropped.
inline std::vector<std::string_view> split_lines(std::string_view text) {
  if (text.substr(0, 3) == "\xEF\xBB\xBF") text.remove_prefix(3);
  std::vector<std::string_view> lines;
  std::size_t begin = 0;
  while (begin < text.size()) {
    std::size_t end = text.find('\n', begin);
    if (end == std::string_view::npos) end = text.size();
    std::string_view line = text.substr(begin, end - begin);
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    lines.push_back(line);
    begin = end + 1;
  }
  return lines;
}

inline bool is_blank(std::string_view line) {
  return line.find_first_not_of(" \t\r") == std::string_view::npos;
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

// "file:line: what"
inline Error input_error(const std::string& file, int line, const std::string& what) {
  return Error(Code::InputError, file + ":" + std::to_string(line) + ": " + what);
}

}  // namespace taut::io_detail
