#pragma once
// --map beside a pipeline with a graph stage: the stage gets the path
// (GraphRequest::map_path) and reads it unless it has its own input. A graph
// stage whose table sets `file` reads that file, so a --map beside it would
// be ignored: the pair is refused instead.
#include <string>

#include "taut/runtime/pipeline.hpp"

namespace taut::cli {

// Throws Error(UsageError) naming --map and the `file` key (file:line:col)
// when `map` is given and the graph stage of `pipeline` (read from
// `config_path`) sets its own `file`.
void refuse_ignored_map(const std::string& map, const std::string& config_path, const Pipeline& pipeline);

}  // namespace taut::cli
