// Shared pieces of the contract suites (see taut/testing/contract.hpp).
#include "taut/testing/contract.hpp"

#include <cctype>
#include <cstdio>
#include <map>

#include <spdlog/logger.h>

#include "taut/plugin/params.hpp"
#include "taut/runtime/registry.hpp"

namespace taut::testing {

std::shared_ptr<Plugin> create_from_registry(const std::string& type, PluginKind kind,
                                             const std::string& params_toml, const std::string& plugin_dir) {
  // One registry per (folder) for the whole test program: modules stay loaded.
  static std::map<std::string, std::shared_ptr<Registry>> registries;
  auto& registry = registries[plugin_dir];
  if (!registry) {
    registry = std::make_shared<Registry>();
    if (!plugin_dir.empty()) registry->add_search_path(plugin_dir);
    registry->scan();
  }
  std::shared_ptr<Plugin> plugin = registry->create(type, kind);
  plugin->set_context({std::string(kind_name(kind)), std::make_shared<spdlog::logger>(type)});
  const Params params = Params::from_toml(params_toml, "<" + type + " contract params>");
  const Status st = plugin->configure(params);
  if (!st.ok()) throw Error(st.code, st.describe());
  for (const std::string& key : params.unread_keys())
    throw Error(Code::ConfigError, params.where(key) + ": " + type + " did not read key '" + key + "'");
  return plugin;
}

std::string contract_name(const std::string& name) {
  std::string s = name;
  for (char& c : s)
    if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
  return s;
}

void expect_none(const Violations& v) {
  for (const std::string& what : v) ADD_FAILURE() << what;
}

std::string point_text(double x, double y) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "(%.6g, %.6g)", x, y);
  return buf;
}

}  // namespace taut::testing
