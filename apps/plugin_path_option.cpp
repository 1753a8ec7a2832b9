#include "plugin_path_option.hpp"

#include <filesystem>

#include "taut/core/status.hpp"

namespace taut::cli {

void add_plugin_path_option(CLI::App* cmd, std::vector<std::string>& paths) {
  cmd->add_option("--plugin-path", paths, "extra plugin folder to search (repeatable)");
}

void add_plugin_paths(Registry& registry, const std::vector<std::string>& paths) {
  for (const std::string& p : paths) {
    std::error_code ec;
    if (!std::filesystem::is_directory(p, ec))
      throw Error(Code::UsageError, "--plugin-path " + p + ": no such folder");
    registry.add_search_path(p);
  }
}

}  // namespace taut::cli
