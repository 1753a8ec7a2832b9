// taut plugins: every plugin the registry finds, and the files it refused;
// with --check FILE.so, one module's descriptor and whether this taut loads it.
#include <iomanip>
#include <iostream>

#include "commands.hpp"
#include "taut/runtime/module_check.hpp"
#include "plugin_path_option.hpp"
#include "taut/runtime/registry.hpp"

namespace taut::cli {

namespace {

struct PluginsOptions {
  std::vector<std::string> paths;
  std::string check;
  std::vector<std::string> old_paths;  // --path, the old spelling
};

// Exit 0 if this taut would load the module, 32 (plugin error) if not.
int run_check(const std::string& file) {
  const ModuleCheck m = check_module(file);
  std::cout << "file:        " << m.file << "\n";
  if (m.descriptor_read) {
    std::cout << "abi:         " << m.abi_version << " (this taut: " << kPluginAbiVersion << ")\n";
    if (m.abi_version == kPluginAbiVersion) {
      const bool known = m.kind >= static_cast<int>(PluginKind::Graph) && m.kind <= kLastPluginKind;
      std::cout << "kind:        " << (known ? kind_name(static_cast<PluginKind>(m.kind)) : "?") << "\n"
                << "type:        " << m.type << "\n"
                << "summary:     " << m.summary << "\n"
                << "fingerprint: " << m.fingerprint << "\n";
    } else {
      std::cout << "descriptor:  laid out for ABI " << m.abi_version << ", not read further\n";
    }
  }
  std::cout << "this taut:   " << TAUT_BUILD_FINGERPRINT << "\n";
  for (const std::string& n : m.verdict.notes) std::cout << "note:        " << n << "\n";
  if (m.loadable()) {
    std::cout << "verdict:     loads\n";
    return 0;
  }
  std::cout << "verdict:     refused: " << m.reason() << "\n";
  std::cerr << "taut plugins: " << m.file << ": refused: " << m.reason() << "\n";
  return static_cast<int>(Code::PluginError);
}

int run_plugins(const PluginsOptions& o) {
  if (!o.check.empty()) return run_check(o.check);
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
  cmd->add_option("--check", o->check,
                  "print one module's descriptor (kind, type, ABI, fingerprint) and whether this taut "
                  "loads it (exit 0) or refuses it, and why (exit 32)");
  add_plugin_path_option(cmd, o->paths);
  cmd->add_option("--path", o->old_paths)->group("");  // hidden alias of --plugin-path
  cmd->callback([o, &exit_code] { exit_code = run_plugins(*o); });
}

}  // namespace taut::cli
