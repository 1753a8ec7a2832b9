#pragma once
// Inside the framework: one linear pass over JSON text, before (or after) a
// real parser reads it. It checks what nlohmann::json accepts or reports
// without a position: nesting deeper than a bound (the parser's and dump()'s
// recursion), numbers that overflow a double, duplicate keys. And it finds
// where a value stands, so that errors about content can name file:line:col.
// Syntax errors are left to the parser.
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

namespace taut::io_detail {

struct TextPosition {
  std::size_t line = 1;    // 1-based
  std::size_t column = 1;  // 1-based, in bytes
};

TextPosition position_of(const std::string& text, std::size_t offset);

// Throws Error(InputError, "file:line:col: why") for nesting deeper than
// `max_depth`, a number outside a double's range, or a key twice in one object.
void check_json_text(const std::string& text, const std::string& file, std::size_t max_depth);

// Where the value at `path` (object keys and array indices, as text) starts.
std::optional<TextPosition> locate_json_value(const std::string& text,
                                              const std::vector<std::string>& path);

// A JSON syntax error as "line:col: invalid JSON: why", from the parser's
// byte count (the offending character included) and its message, without the
// library's "[json.exception...] parse error at ..." prefix. `first_line` is
// the line of the file on which `text` starts.
std::string json_syntax_error(const std::string& text, std::size_t byte, const std::string& what,
                              std::size_t first_line = 1);

// "agents[3].path[2]" -> {"agents", "3", "path", "2"}.
std::vector<std::string> split_json_path(const std::string& where);

}  // namespace taut::io_detail
