#include "module_loader.hpp"

#include <dlfcn.h>
#include <link.h>

#include <cstdint>

namespace taut::detail {

OpenedModule open_module(const std::filesystem::path& file, const ModuleFile& expected) {
  OpenedModule m;
  // Read again just before dlopen: a file replaced since it was indexed is not opened unchecked.
  const ModuleFile now = read_module_file(file);
  if (!now.error.empty()) {
    m.error = now.error;
    return m;
  }
  if (now.descriptor_at != expected.descriptor_at || now.abi_version != expected.abi_version ||
      now.kind != expected.kind || now.type != expected.type || now.fingerprint != expected.fingerprint ||
      now.summary != expected.summary ||
      now.create_at != expected.create_at) {
    m.error = "the file changed after it was read (its descriptor differs)";
    return m;
  }
  try {
    m.library = std::make_shared<boost::dll::shared_library>(file, boost::dll::load_mode::rtld_now);
  } catch (const std::exception& e) {
    // Keep the loader's own words ("undefined symbol: ...") when Boost.DLL quotes them.
    std::string why = e.what();
    const std::string tag = "dlerror system message: ";
    if (auto at = why.find(tag); at != std::string::npos) {
      why = why.substr(at + tag.size());
      why = why.substr(0, why.rfind("):"));
    }
    m.error = "cannot be loaded: " + why;
    return m;
  }
  link_map* map = nullptr;
  if (::dlinfo(m.library->native(), RTLD_DI_LINKMAP, &map) != 0 || !map) {
    m.error = "cannot be loaded: no link map";
    return m;
  }
  const std::uintptr_t base = map->l_addr;
  void* symbol = ::dlsym(m.library->native(), "taut_plugin_descriptor");
  if (reinterpret_cast<std::uintptr_t>(symbol) != base + expected.descriptor_at) {
    m.error = "its loaded taut_plugin_descriptor is not the one in the file";
    return m;
  }
  const auto* d = static_cast<const PluginDescriptor*>(symbol);
  auto same = [base](const void* p, std::uint64_t at) {
    return at == 0 ? p == nullptr : reinterpret_cast<std::uintptr_t>(p) == base + at;
  };
  if (d->abi_version != expected.abi_version || d->kind != expected.kind ||
      !same(d->fingerprint, expected.fingerprint_at) || !same(d->type_name, expected.type_at) ||
      !same(d->summary, expected.summary_at) || !same(reinterpret_cast<const void*>(d->create), expected.create_at)) {
    m.error = "its taut_plugin_descriptor changed while it was loaded (written by its own initialisation?)";
    return m;
  }
  m.descriptor = d;
  return m;
}

}  // namespace taut::detail
