#pragma once
// MovingAI benchmark files: maps (`type octile`, `height`, `width`, `map`,
// then rows) and scenarios (`version 1`, then tab-separated rows). CRLF line
// endings and a missing final newline are accepted. `.` and `G` are free, as
// are LoRR's `E` and `S`; every other character is blocked. Errors throw
// taut::Error(Code::InputError) with "file:line: message".
#include <string>
#include <vector>

#include "taut/core/grid.hpp"

namespace taut {

TAUT_API Grid read_movingai_map(const std::string& path);
TAUT_API Grid parse_movingai_map(const std::string& text, const std::string& source);
TAUT_API void write_movingai_map(const Grid& grid, const std::string& path);  // atomic
TAUT_API std::string movingai_map_text(const Grid& grid);  // what write_movingai_map writes

struct ScenarioEntry {
  int bucket = 0;
  std::string map;
  int width = 0;
  int height = 0;
  Cell start;
  Cell goal;
  double optimal_length = 0.0;
  int line = 0;  // where it was read, for messages
};

struct Scenario {
  std::string path;
  std::vector<ScenarioEntry> entries;
};

TAUT_API Scenario read_scenario(const std::string& path);
TAUT_API Scenario parse_scenario(const std::string& text, const std::string& source);

}  // namespace taut
