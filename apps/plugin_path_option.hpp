#pragma once
// The plugin-folder flag, spelled the same on every subcommand:
// --plugin-path DIR (repeatable).
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "taut/runtime/registry.hpp"

namespace taut::cli {

// Adds --plugin-path to `cmd`, collecting the folders into `paths`.
void add_plugin_path_option(CLI::App* cmd, std::vector<std::string>& paths);

// Adds every folder to the registry's search path. Throws Error(UsageError)
// naming the flag for a folder that does not exist.
void add_plugin_paths(Registry& registry, const std::vector<std::string>& paths);

}  // namespace taut::cli
