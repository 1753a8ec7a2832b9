#pragma once
// What the contract suites share: a factory type per plugin interface, a
// factory that loads a plugin through the registry, and the violation lists
// the checks return.
//
// Every contract is a set of check functions that return the violations they
// found, each one sentence saying what the plugin did wrong ("agent 3 moved
// its goal from (4, 2) to (4.5, 2)"). The GoogleTest suites
// (TAUT_*_CONTRACT_TESTS) run each check and report every violation as a
// failure; taut's own tests call the checks directly on deliberately broken
// plugins to show that each contract can fail.
#include <functional>
#include <iosfwd>
#include <memory>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "taut/plugin/plugin.hpp"

namespace taut::testing {

using Violations = std::vector<std::string>;

template <class Interface>
using Factory = std::function<std::shared_ptr<Interface>()>;

// Creates `type` (which must be of `kind`) through a Registry that scans
// `plugin_dir` (if not empty) and the default search path, then configures it
// from `params_toml` (the keys of its pipeline table). A key the plugin does
// not read throws, as it would be a config error in a pipeline.
std::shared_ptr<Plugin> create_from_registry(const std::string& type, PluginKind kind,
                                             const std::string& params_toml, const std::string& plugin_dir);

// A factory over create_from_registry (one registry per factory, made on first use).
template <class Interface>
Factory<Interface> registry_factory(std::string type, std::string params_toml, std::string plugin_dir = "") {
  return [=]() {
    return std::dynamic_pointer_cast<Interface>(
        create_from_registry(type, Interface::kKind, params_toml, plugin_dir));
  };
}

// One instantiation of a contract suite.
template <class Interface>
struct ContractParam {
  std::string name;
  Factory<Interface> make;
};
template <class Interface>
void PrintTo(const ContractParam<Interface>& p, std::ostream* os) {
  *os << p.name;
}

// The test name of an instantiation: its NAME with non-alphanumerics as '_'.
std::string contract_name(const std::string& name);

// Reports every violation as a GoogleTest failure (non-fatal).
void expect_none(const Violations& v);

// "(x, y)" of a point, for messages.
std::string point_text(double x, double y);

}  // namespace taut::testing

#ifdef TAUT_PLUGIN_DIR
#define TAUT_CONTRACT_PLUGIN_DIR TAUT_PLUGIN_DIR
#else
#define TAUT_CONTRACT_PLUGIN_DIR ""
#endif

// GoogleTest pastes the suite name into identifiers, so each instantiation
// brings the fixture in unqualified inside a namespace of its own. The call
// to link_<FIXTURE>() pulls the suite's TEST_Ps out of the static library.
#define TAUT_CONTRACT_INSTANTIATE(FIXTURE, INTERFACE, NAME, FACTORY)                              \
  namespace taut_contract_##FIXTURE##_##NAME {                                                    \
  using FIXTURE = ::taut::testing::FIXTURE;                                                       \
  [[maybe_unused]] static const bool linked = ::taut::testing::link_##FIXTURE();                  \
  INSTANTIATE_TEST_SUITE_P(                                                                       \
      NAME, FIXTURE,                                                                              \
      ::testing::Values(::taut::testing::ContractParam<INTERFACE>{                                \
          #NAME, ::taut::testing::Factory<INTERFACE>(FACTORY)}),                                  \
      [](const auto& info) { return ::taut::testing::contract_name(info.param.name); });          \
  }
