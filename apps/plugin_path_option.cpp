#include "plugin_path_option.hpp"

#include <filesystem>

#include "taut/core/status.hpp"

namespace taut::cli {

namespace {

void require_folder(const std::string& p) {
  std::error_code ec;
  if (!std::filesystem::is_directory(p, ec))
    throw Error(Code::UsageError, "--plugin-path " + p + ": no such folder");
}

}  // namespace

CLI::Option* add_plugin_path_option(CLI::App* cmd, std::vector<std::string>& paths, const std::string& help) {
  // Checked as the command line is read, whatever the subcommand does with it.
  return cmd->add_option("--plugin-path", paths, help)->each(require_folder);
}

void add_plugin_paths(Registry& registry, const std::vector<std::string>& paths) {
  for (const std::string& p : paths) {
    require_folder(p);
    registry.add_search_path(p);
  }
}

std::vector<std::string> plugin_path_arguments(const std::vector<std::string>& paths) {
  std::vector<std::string> args;
  for (const std::string& p : paths) {
    args.push_back("--plugin-path");
    args.push_back(p);
  }
  return args;
}

}  // namespace taut::cli
