#pragma once
// Inside the framework: the compact plan's two JSON lines, the header (line 2)
// and the statistics after the last window, written and read with messages
// that name the file and where in it (line and column, or byte offset).
#include <string>

#include "taut/io/compact_plan.hpp"
#include "taut/io/plan_file.hpp"

namespace taut::io_detail {

// The header as one JSON line (no newline).
std::string compact_header_json(const CompactPlanHeader& header);

// Reads line 2 of `path`; throws Error(InputError) "path:2:col: ...".
CompactPlanHeader parse_compact_header(const std::string& line, const std::string& path);

// Checks the statistics line that starts at byte `offset` of `path`: a JSON
// object. Throws Error(InputError) "path: statistics at byte N: ...".
void check_compact_stats(const std::string& line, const std::string& path, long offset);

// The statistics as a plan's "stats" (solved, timings_ms, numbers).
void read_compact_stats(const std::string& line, const std::string& path, PlanFile& plan);

}  // namespace taut::io_detail
