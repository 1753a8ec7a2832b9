#pragma once
// Private: the fields the League of Robot Runners added in 2026
// (`delayConfig`, `agentSize`, `agentCounter`, `version`), read into a
// LorrProblem. Every field of the format is read or refused: nothing that
// changes the problem is ignored silently.
#include <string>

#include <nlohmann/json.hpp>

#include "taut/io/lorr.hpp"

namespace taut::io_detail {

// `j` is the problem's top-level object and `text` the file's text (for line
// numbers). Throws Error(InputError) "path:line: message".
void read_lorr_2026_fields(const nlohmann::json& j, const std::string& text, const std::string& path,
                           LorrProblem& problem);

}  // namespace taut::io_detail
