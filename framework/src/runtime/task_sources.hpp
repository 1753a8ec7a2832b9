#pragma once
// The built-in task sources and assigner (registered like plugins).
#include "taut/plugin/descriptor.hpp"

namespace taut {

extern const PluginDescriptor kLorrTaskSourceDescriptor;    // "lorr"
extern const PluginDescriptor kRandomTaskSourceDescriptor;  // "random"
extern const PluginDescriptor kTimedTaskSourceDescriptor;   // "timed_file"
extern const PluginDescriptor kGreedyAssignerDescriptor;    // "greedy"

}  // namespace taut
