#pragma once
// Graph source: builds the grid the pipeline plans on (a MovingAI file, an
// OctoMap slice, ...).
#include <string>

#include "taut/core/deadline.hpp"
#include "taut/core/grid.hpp"
#include "taut/plugin/plugin.hpp"

namespace taut {

struct GraphRequest {
  // The map named on the command line (--map), if any. A source that reads
  // its input from its own parameters may ignore it.
  std::string map_path;
};

class TAUT_API GraphSource : public Plugin {
 public:
  static constexpr PluginKind kKind = PluginKind::Graph;
  virtual Status build(const GraphRequest& request, Grid& out, const Deadline& deadline) = 0;
};

}  // namespace taut
