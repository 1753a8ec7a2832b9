#include "taut/runtime/registry.hpp"

#include <algorithm>
#include <cstdlib>
#include <map>
#include <mutex>
#include <vector>

#include <spdlog/sinks/stdout_color_sinks.h>

#include "builtin_plugins.hpp"
#include "module_file.hpp"
#include "module_loader.hpp"
#include "taut/runtime/module_check.hpp"
#include "taut/core/status.hpp"

namespace taut {

namespace fs = std::filesystem;

namespace {

struct Entry {
  PluginInfo info;
  detail::ModuleFile file;                    // what the module's file says (not for built-ins)
  const PluginDescriptor* descriptor = nullptr;  // set once opened (built-ins: always)
  std::shared_ptr<boost::dll::shared_library> library;
  bool external = false;     // outside default_plugin_dir()
  std::string overrides;     // the bundled module whose type this one took
  std::string refusal;       // why opening it failed
};

bool is_plugin_file(const fs::path& p) {
  const std::string name = p.filename().string();
  return name.rfind("taut_", 0) == 0 && p.extension() == ".so";
}

fs::path canonical_or_absolute(const fs::path& p) {
  std::error_code ec;
  fs::path c = fs::weakly_canonical(fs::absolute(p), ec);
  return ec ? fs::absolute(p) : c;
}

std::shared_ptr<spdlog::logger> default_logger() {
  static auto sink = std::make_shared<spdlog::sinks::stderr_color_sink_mt>();
  auto logger = std::make_shared<spdlog::logger>("plugins", sink);
  logger->set_pattern("[%n] %l: %v");
  logger->set_level(spdlog::level::warn);
  return logger;
}

}  // namespace

struct Registry::Impl {
  std::vector<fs::path> extra_paths;
  std::map<std::string, Entry, std::less<>> entries;
  std::vector<BrokenPlugin> broken;
  std::vector<fs::path> indexed_files;
  fs::path bundled_dir = canonical_or_absolute(default_plugin_dir());
  std::shared_ptr<spdlog::logger> logger = default_logger();
  std::mutex opening;

  Entry* add(Entry e) {
    const std::string type = e.info.type;
    auto it = entries.find(type);
    if (it != entries.end()) {
      Entry& first = it->second;
      if (first.external && first.overrides.empty() && !e.external)
        first.overrides = e.info.file;
      broken.push_back({e.info.file, "type '" + type + "' is already provided by " + first.info.file});
      return nullptr;
    }
    return &entries.emplace(type, std::move(e)).first->second;
  }

  // The index entry of a module file, or null (and the reason recorded) if it is refused.
  Entry* index(const fs::path& abs, bool& seen_before) {
    const std::string name = abs.string();
    seen_before = std::find(indexed_files.begin(), indexed_files.end(), abs) != indexed_files.end();
    if (seen_before) {
      for (auto& [type, e] : entries)
        if (e.info.file == name) return &e;
      return nullptr;
    }
    indexed_files.push_back(abs);
    Entry e;
    e.file = detail::read_module_file(abs);
    std::string why = e.file.error;
    if (why.empty()) why = check_descriptor(e.file.view()).refusal;
    if (!why.empty()) {
      broken.push_back({name, why});
      return nullptr;
    }
    e.info = {static_cast<PluginKind>(e.file.kind), e.file.type, e.file.abi_version, name, e.file.summary};
    e.external = abs.parent_path() != bundled_dir;
    return add(std::move(e));
  }

  // Opens a module's library (once); false with e.refusal set if it is refused.
  bool open(Entry& e) {
    if (e.descriptor) return true;
    if (!e.refusal.empty()) return false;
    detail::OpenedModule opened = detail::open_module(e.info.file, e.file);
    if (!opened.descriptor) {
      e.refusal = opened.error;
      broken.push_back({e.info.file, e.refusal});
      return false;
    }
    e.library = std::move(opened.library);
    e.descriptor = opened.descriptor;
    if (e.external)
      logger->info("loaded plugin module {} (type '{}') from outside the bundled folder {}", e.info.file,
                   e.info.type, bundled_dir.string());
    if (!e.overrides.empty())
      logger->warn("plugin module {} overrides the bundled type '{}' of {}", e.info.file, e.info.type,
                   e.overrides);
    return true;
  }
};

Registry::Registry() : impl_(std::make_unique<Impl>()) {
  for (const PluginDescriptor* d : builtin_plugin_descriptors()) add_builtin(*d);
}
Registry::~Registry() = default;

void Registry::add_search_path(const fs::path& dir) { impl_->extra_paths.push_back(dir); }

std::vector<fs::path> Registry::search_path() const {
  std::vector<fs::path> out = impl_->extra_paths;
  if (const char* env = std::getenv("TAUT_PLUGIN_PATH")) {
    std::string s = env;
    std::size_t start = 0;
    while (start <= s.size()) {
      const std::size_t end = std::min(s.find(':', start), s.size());
      if (end > start) out.emplace_back(s.substr(start, end - start));
      start = end + 1;
    }
  }
  out.push_back(default_plugin_dir());
  return out;
}

void Registry::scan() {
  for (const fs::path& dir : search_path()) {
    std::error_code ec;
    if (!fs::is_directory(dir, ec)) continue;
    std::vector<fs::path> files;
    for (const auto& e : fs::directory_iterator(dir, ec))
      if (e.is_regular_file(ec) && is_plugin_file(e.path())) files.push_back(e.path());
    std::sort(files.begin(), files.end());
    std::lock_guard<std::mutex> lock(impl_->opening);
    bool seen_before = false;
    for (const fs::path& f : files) impl_->index(canonical_or_absolute(f), seen_before);
  }
}

bool Registry::load(const fs::path& file) {
  const fs::path abs = canonical_or_absolute(file);
  std::lock_guard<std::mutex> lock(impl_->opening);
  bool seen_before = false;
  Entry* e = impl_->index(abs, seen_before);
  if (!e) return seen_before;  // as before: refused once, not again
  return impl_->open(*e);
}

void Registry::set_logger(std::shared_ptr<spdlog::logger> logger) {
  if (logger) impl_->logger = std::move(logger);
}

void Registry::add_builtin(const PluginDescriptor& d) {
  if (std::string why = check_descriptor(d).refusal; !why.empty())
    throw Error(Code::InternalError, "built-in plugin refused: " + why);
  Entry e;
  e.info = {static_cast<PluginKind>(d.kind), d.type_name, d.abi_version, "(built-in)",
            d.summary ? d.summary : ""};
  e.descriptor = &d;
  impl_->add(std::move(e));
}

std::vector<PluginInfo> Registry::plugins() const {
  std::vector<PluginInfo> out;
  for (const auto& [type, e] : impl_->entries) out.push_back(e.info);
  return out;
}

const std::vector<BrokenPlugin>& Registry::broken() const { return impl_->broken; }

bool Registry::has(std::string_view type) const { return impl_->entries.count(type) > 0; }

std::string Registry::unknown_type_message(std::string_view type) const {
  std::string msg = "unknown plugin type '" + std::string(type) + "'; known types:";
  for (const auto& [t, e] : impl_->entries) msg += " " + t + " (" + kind_name(e.info.kind) + ")";
  if (!impl_->broken.empty())
    msg += "; " + std::to_string(impl_->broken.size()) +
           " plugin file(s) were refused, `taut plugins` says why";
  return msg;
}

const PluginInfo* Registry::find(std::string_view type) const {
  auto it = impl_->entries.find(type);
  return it == impl_->entries.end() ? nullptr : &it->second.info;
}

std::shared_ptr<Plugin> Registry::create(std::string_view type, PluginKind kind) const {
  auto it = impl_->entries.find(type);
  if (it == impl_->entries.end()) throw Error(Code::PluginError, unknown_type_message(type));
  Entry& e = it->second;
  if (e.info.kind != kind)
    throw Error(Code::PluginError, "plugin '" + std::string(type) + "' is a " +
                                       kind_name(e.info.kind) + ", not a " + kind_name(kind));
  {
    std::lock_guard<std::mutex> lock(impl_->opening);
    if (!impl_->open(e))
      throw Error(Code::PluginError, "plugin '" + std::string(type) + "' (" + e.info.file +
                                         ") was refused: " + e.refusal);
  }
  Plugin* raw = nullptr;
  try {
    raw = e.descriptor->create();
  } catch (const std::exception& ex) {
    throw Error(Code::PluginError, "plugin '" + std::string(type) + "' (" + e.info.file +
                                       ") failed to create an instance: " + ex.what());
  } catch (...) {
    throw Error(Code::PluginError, "plugin '" + std::string(type) + "' (" + e.info.file +
                                       ") failed to create an instance");
  }
  if (!raw)
    throw Error(Code::PluginError, "plugin '" + std::string(type) + "' returned no instance");
  // The deleter holds the library: an instance never outlives its code.
  auto lib = e.library;
  return std::shared_ptr<Plugin>(raw, [lib](Plugin* p) { delete p; });
}

fs::path default_plugin_dir() {
  std::error_code ec;
  fs::path exe = fs::read_symlink("/proc/self/exe", ec);
#ifndef TAUT_PLUGIN_RELATIVE_DIR
#define TAUT_PLUGIN_RELATIVE_DIR "../lib/taut/plugins"
#endif
  if (ec) return fs::path(TAUT_PLUGIN_RELATIVE_DIR);
  return (exe.parent_path() / TAUT_PLUGIN_RELATIVE_DIR).lexically_normal();
}

}  // namespace taut
