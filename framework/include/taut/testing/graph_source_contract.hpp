#pragma once
// The contract every graph source meets, as a GoogleTest suite:
//
//   #include "taut/testing/graph_source_contract.hpp"
//   TAUT_GRAPH_SOURCE_CONTRACT_TESTS(Slice, "octomap_slice", "file = \"maps/geb079.bt\"", "")
//
// The last argument is the request's map path (--map), for sources that read
// it; "" for sources that read their input from their own keys. It holds a
// source to its job:
//   - it builds a non-empty grid with at least one free cell and a world frame
//     of positive resolution;
//   - the grid is the same on two builds of one instance and on a second
//     instance;
//   - an expired deadline ends well: ok with a valid grid, or Timeout;
//   - a map path that does not exist is an input error (Code::InputError),
//     not a crash, unless the source ignores the map path altogether.
#include "taut/plugin/graph_source.hpp"
#include "taut/testing/contract.hpp"

namespace taut::testing {

using GraphSourceFactory = Factory<GraphSource>;

Violations check_graph_source_builds(const GraphSourceFactory& make, const GraphRequest& request);
Violations check_graph_source_deterministic(const GraphSourceFactory& make, const GraphRequest& request);
Violations check_graph_source_expired_deadline(const GraphSourceFactory& make, const GraphRequest& request);
Violations check_graph_source_missing_map(const GraphSourceFactory& make, const GraphRequest& request);

struct GraphSourceParam {
  std::string name;
  GraphSourceFactory make;
  GraphRequest request;
};
void PrintTo(const GraphSourceParam& p, std::ostream* os);

// Referenced by the TAUT_*_CONTRACT_TESTS macros so the linker keeps the suite.
bool link_GraphSourceContract();

class GraphSourceContract : public ::testing::TestWithParam<GraphSourceParam> {};

}  // namespace taut::testing

#define TAUT_GRAPH_SOURCE_CONTRACT_TESTS_WITH(NAME, FACTORY, MAP_PATH)                               \
  namespace taut_contract_GraphSourceContract_##NAME {                                               \
  using GraphSourceContract = ::taut::testing::GraphSourceContract;                                  \
  [[maybe_unused]] static const bool linked = ::taut::testing::link_GraphSourceContract();           \
  INSTANTIATE_TEST_SUITE_P(NAME, GraphSourceContract,                                                \
                           ::testing::Values(::taut::testing::GraphSourceParam{                      \
                               #NAME, ::taut::testing::GraphSourceFactory(FACTORY),                  \
                               ::taut::GraphRequest{MAP_PATH}}),                                     \
                           [](const auto& info) { return ::taut::testing::contract_name(info.param.name); }); \
  }

#define TAUT_GRAPH_SOURCE_CONTRACT_TESTS(NAME, TYPE, PARAMS_TOML, MAP_PATH)                 \
  TAUT_GRAPH_SOURCE_CONTRACT_TESTS_WITH(                                                    \
      NAME, ::taut::testing::registry_factory<::taut::GraphSource>(TYPE, PARAMS_TOML,       \
                                                                  TAUT_CONTRACT_PLUGIN_DIR), \
      MAP_PATH)
