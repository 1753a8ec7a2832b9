// Pipeline TOML files (framework/src/runtime/pipeline_builder.cpp, Params) with
// the real plugins, so every stage's configure() sees the fuzzed keys.
#include <string>

#include "fuzz_target.hpp"
#include "taut/runtime/pipeline.hpp"
#include "taut/runtime/registry.hpp"

TAUT_FUZZ_TARGET(pipeline_toml) {
  static taut::Registry* registry = [] {
    auto* r = new taut::Registry();  // never destroyed: plugins stay loaded
    r->add_search_path(TAUT_PLUGIN_DIR);
    r->scan();
    return r;
  }();
  taut::Pipeline pipeline = taut::Pipeline::from_string(std::string(data), "fuzz.toml", *registry);
  (void)pipeline.stage_ids();
}
