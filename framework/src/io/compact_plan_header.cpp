// The compact plan's header and statistics lines (see compact_plan_header.hpp).
#include "compact_plan_header.hpp"

#include <set>

#include "json_reader.hpp"
#include "json_scan.hpp"
#include "taut/core/status.hpp"

namespace taut::io_detail {

namespace {

constexpr std::size_t kMaxDepth = 8;  // the header nests 3 levels

// Parses JSON text; a syntax error becomes "prefix:line:col: invalid JSON ...".
Json parse_line(const std::string& text, const std::string& file) {
  check_json_text(text, file, kMaxDepth);
  try {
    return Json::parse(text);
  } catch (const Json::parse_error& e) {
    throw Error(Code::InputError, file + ":" + json_syntax_error(text, e.byte, e.what()));
  }
}

}  // namespace

std::string compact_header_json(const CompactPlanHeader& header) {
  nlohmann::ordered_json j;
  j["map"] = header.map;
  j["width"] = header.width;
  j["height"] = header.height;
  if (!header.map_hash.empty()) j["map_hash"] = header.map_hash;
  j["agents"] = nlohmann::ordered_json::array();
  for (std::size_t i = 0; i < header.agents.size(); ++i)
    j["agents"].push_back({{"id", header.agents[i].id},
                           {"radius", header.agents[i].radius},
                           {"start", {header.starts[i].x, header.starts[i].y}}});
  return j.dump(-1, ' ', false, nlohmann::ordered_json::error_handler_t::replace);
}

CompactPlanHeader parse_compact_header(const std::string& line, const std::string& path) {
  // A newline in front puts every position the readers report on line 2.
  std::string text(1, '\n');
  text += line;
  const Json j = parse_line(text, path);
  const Reader r(path, text);
  if (!j.is_object()) r.fail("", "header: expected a JSON object");
  CompactPlanHeader h;
  const auto string_member = [&](const char* key, bool required) {
    auto it = j.find(key);
    if (it == j.end()) {
      if (required) r.fail("", std::string("header: missing \"") + key + "\"");
      return std::string();
    }
    if (!it->is_string()) r.fail(key, "expected a string, got " + quote(*it));
    return it->get<std::string>();
  };
  h.map = string_member("map", true);
  h.map_hash = string_member("map_hash", false);
  h.width = r.integer(r.member(j, "width", ""), "width");
  h.height = r.integer(r.member(j, "height", ""), "height");
  if (h.width <= 0 || h.height <= 0)
    r.fail("width", "map size " + std::to_string(h.width) + "x" + std::to_string(h.height) + " is not positive");
  const Json& agents = r.member(j, "agents", "");
  if (!agents.is_array()) r.fail("agents", "expected an array");
  std::set<int> ids;
  for (std::size_t i = 0; i < agents.size(); ++i) {
    const std::string where = "agents[" + std::to_string(i) + "]";
    const Json& a = agents[i];
    if (!a.is_object()) r.fail(where, "expected an object");
    const int id = r.integer(r.member(a, "id", where), where + ".id");
    if (!ids.insert(id).second) r.fail(where + ".id", "id " + std::to_string(id) + " appears twice");
    const Json& radius = r.member(a, "radius", where);
    if (!radius.is_number()) r.fail(where + ".radius", "expected a number, got " + quote(radius));
    const double rad = radius.get<double>();
    if (!(rad > 0.0 && rad < 0.5)) r.fail(where + ".radius", quote(radius) + " is outside (0, 0.5)");
    h.agents.push_back({id, rad});
    h.starts.push_back(r.cell(r.member(a, "start", where), where + ".start", h.width, h.height));
  }
  return h;
}

void check_compact_stats(const std::string& line, const std::string& path, long offset) {
  // Positions as byte offsets in the file: the statistics follow binary windows.
  const auto fail = [&](std::size_t column, const std::string& why) {
    throw Error(Code::InputError, path + ": byte " + std::to_string(offset + long(column) - 1) +
                                      ": statistics: " + why);
  };
  // Both checks report ":1:col: why" for an empty file name.
  const auto rethrow = [&](const std::string& message) {
    const std::size_t col_at = message.find(':', 1) + 1, why_at = message.find(": ", col_at);
    fail(std::stoul(message.substr(col_at, why_at - col_at)), message.substr(why_at + 2));
  };
  try {
    check_json_text(line, "", kMaxDepth);
  } catch (const Error& e) {
    rethrow(e.what());
  }
  try {
    if (!Json::parse(line).is_object()) fail(1, "expected a JSON object");
  } catch (const Json::parse_error& e) {
    rethrow(":" + json_syntax_error(line, e.byte, e.what()));
  }
}

void read_compact_stats(const std::string& line, const std::string& path, PlanFile& plan) {
  if (line.empty()) return;
  const Json j = Json::parse(line, nullptr, /*allow_exceptions=*/false);  // checked by the reader
  if (!j.is_object()) throw Error(Code::InputError, path + ": statistics: expected a JSON object");
  read_plan_stats(Reader(path + ": statistics", line), j, plan);
}

}  // namespace taut::io_detail
