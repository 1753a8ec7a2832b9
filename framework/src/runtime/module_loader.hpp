#pragma once
// Opening a plugin module: shared by the registry and check_module().
#include <vector>  // before Boost.DLL in std::filesystem mode

#include <filesystem>
#include <memory>
#include <string>

#include <boost/dll/shared_library.hpp>

#include "taut/plugin/descriptor.hpp"

namespace taut::detail {

struct OpenedModule {
  std::shared_ptr<boost::dll::shared_library> library;
  const PluginDescriptor* descriptor = nullptr;
  std::string error;  // "cannot be loaded: ..." or "no taut_plugin_descriptor symbol ..."
};

// dlopen with RTLD_NOW (unresolved symbols fail here, not at the plugin's first
// call), then the descriptor symbol.
OpenedModule open_module(const std::filesystem::path& file);

}  // namespace taut::detail
