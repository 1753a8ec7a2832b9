// taut plugins: every plugin the registry finds, and the files it refused.
#include <iomanip>
#include <iostream>

#include "commands.hpp"
#include "plugin_path_option.hpp"
#include "taut/runtime/registry.hpp"

namespace taut::cli {

namespace {

struct PluginsOptions {
  std::vector<std::string> paths;
  std::vector<std::string> old_paths;  // --path, the old spelling
};

int run_plugins(const PluginsOptions& o) {
  Registry registry;
  add_plugin_paths(registry, o.paths);
  add_plugin_paths(registry, o.old_paths);
  registry.scan();
  std::cout << "search path:";
  for (const auto& p : registry.search_path()) std::cout << ' ' << p.string();
  std::cout << "\n" << std::left << std::setw(10) << "kind" << std::setw(16) << "type" << std::setw(5)
            << "abi" << "file\n";
  for (const PluginInfo& p : registry.plugins())
    std::cout << std::setw(10) << kind_name(p.kind) << std::setw(16) << p.type << std::setw(5)
              << p.abi_version << p.file << "\n";
  for (const BrokenPlugin& b : registry.broken())
    std::cout << "refused " << b.file << ": " << b.reason << "\n";
  return 0;
}

}  // namespace

void add_plugins_command(CLI::App& app, int& exit_code) {
  auto o = std::make_shared<PluginsOptions>();
  CLI::App* cmd = app.add_subcommand("plugins", "List the plugins found (kind, type, ABI, file) and the "
                                                "files refused, with the reason");
  add_plugin_path_option(cmd, o->paths);
  cmd->add_option("--path", o->old_paths)->group("");  // hidden alias of --plugin-path
  cmd->callback([o, &exit_code] { exit_code = run_plugins(*o); });
}

}  // namespace taut::cli
