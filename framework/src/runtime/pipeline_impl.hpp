#pragma once
// Inside the framework: the configured stages of a Pipeline.
#include <memory>
#include <string>
#include <vector>

#include "taut/plugin/configuration_generator.hpp"
#include "taut/plugin/conflict_resolver.hpp"
#include "taut/plugin/graph_source.hpp"
#include "taut/plugin/smoother.hpp"
#include "taut/runtime/pipeline.hpp"

namespace taut {

struct Stage {
  std::string id;    // the instance id (its TOML table name)
  std::string type;  // the plugin type
  PluginKind kind;
  std::shared_ptr<Plugin> plugin;
};

struct Pipeline::Impl {
  std::string source;
  PipelineSettings settings;
  std::vector<Stage> stages;  // in run order
  std::shared_ptr<GraphSource> graph;  // the graph stage or the built-in MovingAI source
  std::string graph_id = "graph";
  bool has_graph_stage = false;  // false: the built-in MovingAI source
};

// Parses the TOML text and configures every stage (pipeline_builder.cpp).
std::unique_ptr<Pipeline::Impl> build_pipeline(const std::string& toml, const std::string& source,
                                               Registry& registry);

}  // namespace taut
