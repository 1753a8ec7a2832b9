#include "map_flag.hpp"

#include <toml++/toml.h>

namespace taut::cli {

void refuse_ignored_map(const std::string& map, const std::string& config_path, const Pipeline& pipeline) {
  if (map.empty() || !pipeline.has_graph_stage()) return;
  const std::string stage = pipeline.stage_ids().front();
  toml::table doc;
  try {
    doc = toml::parse_file(config_path);
  } catch (const std::exception&) {
    return;  // the pipeline was read from it: it parses
  }
  const toml::node* file = doc[stage]["file"].node();
  if (!file) return;  // the stage reads --map
  const toml::source_position at = file->source().begin;
  throw Error(Code::UsageError, "--map " + map + ": the graph stage '" + stage + "' reads its own file (" +
                                    config_path + ":" + std::to_string(at.line) + ":" +
                                    std::to_string(at.column) + ": " + stage +
                                    ".file), so --map would be ignored; drop one of them");
}

}  // namespace taut::cli
