#pragma once
// Inside the framework: reading a parsed JSON document with messages that
// name the file, the line and column of the value, and where in the document
// it is ("file:3:14: agents[0].radius: expected a number, got \"x\"").
// The plan file and the compact plan's header and statistics share it.
#include <limits>
#include <nlohmann/json.hpp>
#include <string>

#include "json_scan.hpp"
#include "taut/core/grid.hpp"
#include "taut/core/status.hpp"
#include "taut/io/plan_file.hpp"

namespace taut::io_detail {

using Json = nlohmann::json;

inline constexpr std::size_t kMaxQuoted = 40;  // characters of a bad value shown in a message

// A bad value for a message: short scalars as written, the rest described.
inline std::string quote(const Json& v) {
  if (v.is_array()) return "an array of " + std::to_string(v.size());
  if (v.is_object()) return "an object";
  if (v.is_binary()) return "an array";
  std::string s = v.dump(-1, ' ', false, Json::error_handler_t::replace);
  if (s.size() > kMaxQuoted) s = s.substr(0, kMaxQuoted) + "...";
  return s;
}

// Reports "file:line:col: where: what" (the line and column of the value
// `where` names, when the text shows where it is).
class Reader {
 public:
  Reader(std::string file, const std::string& text) : file_(std::move(file)), text_(text) {}

  [[noreturn]] void fail(const std::string& where, const std::string& what) const {
    std::string at = file_;
    if (const auto p = io_detail::locate_json_value(text_, io_detail::split_json_path(where)))
      at += ":" + std::to_string(p->line) + ":" + std::to_string(p->column);
    throw Error(Code::InputError, at + ": " + (where.empty() ? "" : where + ": ") + what);
  }
  const Json& member(const Json& obj, const char* key, const std::string& where) const {
    auto it = obj.find(key);
    if (it == obj.end()) fail(where, std::string("missing \"") + key + "\"");
    return *it;
  }
  int integer(const Json& v, const std::string& where) const {
    constexpr long long lo = std::numeric_limits<int>::min(), hi = std::numeric_limits<int>::max();
    if (!v.is_number_integer()) fail(where, "expected an integer, got " + quote(v));
    if (v.is_number_unsigned() ? v.get<unsigned long long>() > hi
                               : (v.get<long long>() < lo || v.get<long long>() > hi))
      fail(where, "integer " + quote(v) + " out of range");
    return v.get<int>();
  }
  double number(const Json& v, const std::string& where) const {
    if (v.is_null()) return std::numeric_limits<double>::quiet_NaN();  // written for NaN
    if (!v.is_number()) fail(where, "expected a number, got " + quote(v));
    return v.get<double>();
  }
  Cell cell(const Json& v, const std::string& where, int width, int height) const {
    if (!v.is_array() || v.size() != 2) fail(where, "expected [x, y], got " + quote(v));
    const Cell c{integer(v[0], where + "[0]"), integer(v[1], where + "[1]")};
    if (c.x < 0 || c.y < 0 || c.x >= width || c.y >= height)
      fail(where, "(" + std::to_string(c.x) + ", " + std::to_string(c.y) + ") is outside the " +
                      std::to_string(width) + "x" + std::to_string(height) + " map");
    return c;
  }

 private:
  std::string file_;
  const std::string& text_;
};

// The entries of a plan's "stats" object: "solved", "timings_ms" and numbers.
void read_plan_stats(const Reader& r, const Json& stats, PlanFile& plan);

}  // namespace taut::io_detail
