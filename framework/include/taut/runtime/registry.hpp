#pragma once
// The plugin registry. It finds plugin modules (taut_*.so) in folders and
// creates instances whose deleter keeps the module loaded. Built-in plugins
// (the MovingAI graph source, the task sources, the greedy assigner) need no file.
//
// Index first, load on use. scan() reads each module as a file and runs none
// of its code: the ELF checks (a complete 64-bit shared object of this
// machine) and the descriptor, read from the file with its pointers checked
// to point into the module (framework/src/runtime/module_file.hpp), then its
// ABI version, build fingerprint and kind (the rule is in module_check.hpp).
// A module is opened (dlopen with RTLD_NOW, which runs its constructors; a
// missing symbol is refused here, not at its first call) only when an
// instance of one of its types is created, so a pipeline loads the modules
// of its stages and no other. A module refused when it is opened is listed in
// broken() and create() throws a plugin error naming why.
//
// A module is code taut runs with its own rights: a config's plugin_path, the
// TAUT_PLUGIN_PATH variable and --plugin-path are as trusted as the binary.
// Each module opened from outside default_plugin_dir() is logged at info,
// and a type such a module takes from a bundled module is logged once at warn.
//
// Search path, in order: folders added with add_search_path() (the pipeline's
// `plugin_path` key), the TAUT_PLUGIN_PATH environment variable (':'-separated),
// then <dir of the running executable>/../<libdir>/taut/plugins (the same in
// the build tree and in an install).
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include <spdlog/logger.h>

#include "taut/plugin/descriptor.hpp"

namespace taut {

struct PluginInfo {
  PluginKind kind;
  std::string type;
  std::uint32_t abi_version = 0;
  std::string file;  // "(built-in)" for built-ins
  std::string summary;
};

struct BrokenPlugin {
  std::string file;
  std::string reason;
};

class TAUT_API Registry {
 public:
  Registry();  // built-ins only; call scan() to find modules
  ~Registry();
  Registry(const Registry&) = delete;
  Registry& operator=(const Registry&) = delete;

  void add_search_path(const std::filesystem::path& dir);
  std::vector<std::filesystem::path> search_path() const;
  // Indexes every taut_*.so in the search path (the first one of a type wins),
  // running none of their code.
  void scan();
  // Indexes one module and opens it now; returns false and records the reason
  // if it is refused.
  bool load(const std::filesystem::path& file);
  // Where the registry logs the modules it opens (default: stderr at warn).
  void set_logger(std::shared_ptr<spdlog::logger> logger);

  std::vector<PluginInfo> plugins() const;
  const std::vector<BrokenPlugin>& broken() const;
  bool has(std::string_view type) const;
  // "unknown plugin type 'x'; known types: ...", with a hint when modules were refused.
  std::string unknown_type_message(std::string_view type) const;
  // The plugin providing `type`, or null.
  const PluginInfo* find(std::string_view type) const;

  // A new instance of `type`, which must be of `kind`; opens its module on
  // first use (thread-safe). Throws Error(PluginError) naming the type and,
  // when unknown, the broken modules seen, or why its module was refused.
  std::shared_ptr<Plugin> create(std::string_view type, PluginKind kind) const;

  template <class Interface>
  std::shared_ptr<Interface> create(std::string_view type) const {
    return std::dynamic_pointer_cast<Interface>(create(type, Interface::kKind));
  }

  // Registers a plugin compiled into the host program.
  void add_builtin(const PluginDescriptor& descriptor);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// <dir of the running executable>/../<libdir>/taut/plugins
TAUT_API std::filesystem::path default_plugin_dir();

}  // namespace taut
