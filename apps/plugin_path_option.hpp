#pragma once
// The plugin-folder flag, spelled the same on every subcommand:
// --plugin-path DIR (repeatable). A folder that does not exist is a usage
// error (33) on every subcommand, as the command line is read.
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "taut/runtime/registry.hpp"

namespace taut::cli {

// Adds --plugin-path to `cmd`, collecting the folders into `paths`; each must
// be a folder (else Error(UsageError) naming the flag).
CLI::Option* add_plugin_path_option(CLI::App* cmd, std::vector<std::string>& paths,
                                    const std::string& help = "extra plugin folder to search (repeatable)");

// Adds every folder to the registry's search path. Throws Error(UsageError)
// naming the flag for a folder that does not exist.
void add_plugin_paths(Registry& registry, const std::vector<std::string>& paths);

// The folders as arguments of a child taut: --plugin-path P1 --plugin-path P2 ...
std::vector<std::string> plugin_path_arguments(const std::vector<std::string>& paths);

}  // namespace taut::cli
