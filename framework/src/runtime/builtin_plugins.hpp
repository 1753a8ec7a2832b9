#pragma once
// Plugins compiled into the framework (no module file needed).
#include <vector>

#include "taut/plugin/descriptor.hpp"

namespace taut {

std::vector<const PluginDescriptor*> builtin_plugin_descriptors();

}  // namespace taut
