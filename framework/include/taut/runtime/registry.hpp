#pragma once
// The plugin registry. It scans folders for plugin modules (taut_*.so),
// loads each with RTLD_NOW (a module with a missing symbol is refused at load,
// not at its first call), checks its descriptor (ABI version, build
// fingerprint, kind: the rule is in module_check.hpp) and creates instances
// whose deleter keeps the module loaded. Built-in plugins (the MovingAI graph source) need no file.
//
// Search path, in order: folders added with add_search_path() (the pipeline's
// `plugin_path` key), the TAUT_PLUGIN_PATH environment variable (':'-separated),
// then <dir of the running executable>/../<libdir>/taut/plugins (the same in
// the build tree and in an install).
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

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
  // Loads every taut_*.so in the search path (first one of a type wins).
  void scan();
  // Loads one module; returns false and records the reason if it is refused.
  bool load(const std::filesystem::path& file);

  std::vector<PluginInfo> plugins() const;
  const std::vector<BrokenPlugin>& broken() const;
  bool has(std::string_view type) const;
  // "unknown plugin type 'x'; known types: ...", with a hint when modules were refused.
  std::string unknown_type_message(std::string_view type) const;
  // The plugin providing `type`, or null.
  const PluginInfo* find(std::string_view type) const;

  // A new instance of `type`, which must be of `kind`. Throws Error(PluginError)
  // naming the type and, when unknown, the broken modules seen.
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
