#pragma once
// taut validate on a compact plan file (taut run's output for large runs):
// checked window by window with the exact validator.
#include <string>

#include "taut/io/ros_map.hpp"

namespace taut::cli {

int validate_compact_command(const std::string& plan, const std::string& map, UnknownCells unknown,
                             int show);

}  // namespace taut::cli
