#include "taut/runtime/registry.hpp"

#include <algorithm>
#include <cstdlib>
#include <cstring>
#include <map>
#include <vector>

#include <boost/dll/shared_library.hpp>

#include "builtin_plugins.hpp"
#include "taut/core/status.hpp"

namespace taut {

namespace fs = std::filesystem;

namespace {

struct Entry {
  PluginInfo info;
  const PluginDescriptor* descriptor = nullptr;
  std::shared_ptr<boost::dll::shared_library> library;  // null for built-ins
};

bool is_plugin_file(const fs::path& p) {
  const std::string name = p.filename().string();
  return name.rfind("taut_", 0) == 0 && p.extension() == ".so";
}

// Why a descriptor is refused, or empty if it is fine.
std::string check_descriptor(const PluginDescriptor& d) {
  if (d.abi_version != kPluginAbiVersion)
    return "built for plugin ABI " + std::to_string(d.abi_version) + ", this taut has ABI " +
           std::to_string(kPluginAbiVersion);
  if (!d.fingerprint || std::strcmp(d.fingerprint, TAUT_BUILD_FINGERPRINT) != 0)
    return std::string("built as '") + (d.fingerprint ? d.fingerprint : "?") +
           "', this taut is '" TAUT_BUILD_FINGERPRINT "'";
  if (d.kind < static_cast<int>(PluginKind::Graph) || d.kind > kLastPluginKind)
    return "unknown plugin kind " + std::to_string(d.kind);
  if (!d.type_name || !*d.type_name) return "descriptor has no type name";
  if (!d.create) return "descriptor has no create function";
  return {};
}

}  // namespace

struct Registry::Impl {
  std::vector<fs::path> extra_paths;
  std::map<std::string, Entry, std::less<>> entries;
  std::vector<BrokenPlugin> broken;
  std::vector<fs::path> loaded_files;

  void add(Entry e) {
    const std::string type = e.info.type;
    auto it = entries.find(type);
    if (it != entries.end()) {
      broken.push_back({e.info.file, "type '" + type + "' is already provided by " + it->second.info.file});
      return;
    }
    entries.emplace(type, std::move(e));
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
    for (const fs::path& f : files) load(f);
  }
}

bool Registry::load(const fs::path& file) {
  std::error_code ec;
  fs::path abs = fs::weakly_canonical(fs::absolute(file), ec);
  if (ec) abs = fs::absolute(file);
  if (std::find(impl_->loaded_files.begin(), impl_->loaded_files.end(), abs) !=
      impl_->loaded_files.end())
    return true;
  impl_->loaded_files.push_back(abs);
  const std::string name = abs.string();
  auto fail = [&](const std::string& why) {
    impl_->broken.push_back({name, why});
    return false;
  };
  std::shared_ptr<boost::dll::shared_library> lib;
  try {
    // RTLD_NOW: unresolved symbols fail here, not at the plugin's first call.
    lib = std::make_shared<boost::dll::shared_library>(abs, boost::dll::load_mode::rtld_now);
  } catch (const std::exception& e) {
    // Keep the loader's own words ("undefined symbol: ...") when Boost.DLL quotes them.
    std::string why = e.what();
    const std::string tag = "dlerror system message: ";
    if (auto at = why.find(tag); at != std::string::npos) {
      why = why.substr(at + tag.size());
      why = why.substr(0, why.rfind("):"));
    }
    return fail("cannot be loaded: " + why);
  }
  if (!lib->has("taut_plugin_descriptor"))
    return fail("no taut_plugin_descriptor symbol (not a taut plugin?)");
  const auto& d = lib->get<const PluginDescriptor>("taut_plugin_descriptor");
  if (std::string why = check_descriptor(d); !why.empty()) return fail(why);
  Entry e;
  e.info = {static_cast<PluginKind>(d.kind), d.type_name, d.abi_version, name,
            d.summary ? d.summary : ""};
  e.descriptor = &d;
  e.library = std::move(lib);
  impl_->add(std::move(e));
  return true;
}

void Registry::add_builtin(const PluginDescriptor& d) {
  if (std::string why = check_descriptor(d); !why.empty())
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
  const Entry& e = it->second;
  if (e.info.kind != kind)
    throw Error(Code::PluginError, "plugin '" + std::string(type) + "' is a " +
                                       kind_name(e.info.kind) + ", not a " + kind_name(kind));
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
  if (ec) return fs::path("lib/taut/plugins");
  return (exe.parent_path() / ".." / "lib" / "taut" / "plugins").lexically_normal();
}

}  // namespace taut
