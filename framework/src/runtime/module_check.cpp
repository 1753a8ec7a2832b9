#include "taut/runtime/module_check.hpp"

#include <cstring>
#include <map>
#include <sstream>

#include "module_loader.hpp"

namespace taut {

namespace {

using Fields = std::map<std::string, std::string>;

// "k=v k=v ..." -> fields; empty if any token is not k=v.
Fields parse_fingerprint(const char* text) {
  Fields f;
  std::istringstream in(text ? text : "");
  std::string token;
  while (in >> token) {
    const auto eq = token.find('=');
    if (eq == std::string::npos || eq == 0) return {};
    f[token.substr(0, eq)] = token.substr(eq + 1);
  }
  return f;
}

struct Field {
  const char* key;
  const char* meaning;
};
// Fields that change the binary interface when they differ.
constexpr Field kBreaking[] = {
    {"taut", "framework version (0.x: each minor release may change the plugin ABI)"},
    {"stdlib", "C++ standard library (std::string and containers differ between them)"},
    {"cxx11abi", "libstdc++ dual ABI (_GLIBCXX_USE_CXX11_ABI changes std::string and std::list)"},
    {"debug", "libstdc++ debug containers (_GLIBCXX_DEBUG changes container layouts)"},
};
// Fields reported but allowed to differ.
constexpr Field kHarmless[] = {
    {"compiler", "GCC and Clang share the Itanium C++ ABI"},
    {"std", "libstdc++ keeps one ABI across -std levels"},
};

}  // namespace

FingerprintCheck check_descriptor(const PluginDescriptor& d) {
  FingerprintCheck c;
  if (d.abi_version != kPluginAbiVersion) {
    c.refusal = "built for plugin ABI " + std::to_string(d.abi_version) + ", this taut has ABI " +
                std::to_string(kPluginAbiVersion) + "; rebuild it against this taut's headers";
    return c;
  }
  const std::string theirs = d.fingerprint ? d.fingerprint : "";
  const Fields mine = parse_fingerprint(TAUT_BUILD_FINGERPRINT), them = parse_fingerprint(d.fingerprint);
  if (them.empty()) {
    c.refusal = "fingerprint '" + theirs + "' is not in this taut's format ('" TAUT_BUILD_FINGERPRINT
                "'); rebuild it against this taut's headers";
    return c;
  }
  auto value = [](const Fields& f, const char* k) {
    auto it = f.find(k);
    return it == f.end() ? std::string("(none)") : it->second;
  };
  for (const Field& f : kBreaking)
    if (value(mine, f.key) != value(them, f.key)) {
      c.refusal = std::string("built with ") + f.key + "=" + value(them, f.key) + ", this taut has " + f.key +
                  "=" + value(mine, f.key) + ": the " + f.meaning + " must match (plugin '" + theirs + "')";
      return c;
    }
  for (const Field& f : kHarmless)
    if (value(mine, f.key) != value(them, f.key))
      c.notes.push_back(std::string(f.key) + " " + value(them, f.key) + " differs from this taut's " +
                        value(mine, f.key) + ", which is fine: " + f.meaning);
  if (d.kind < static_cast<int>(PluginKind::Graph) || d.kind > kLastPluginKind)
    c.refusal = "unknown plugin kind " + std::to_string(d.kind);
  else if (!d.type_name || !*d.type_name)
    c.refusal = "descriptor has no type name";
  else if (!d.create)
    c.refusal = "descriptor has no create function";
  return c;
}

ModuleCheck check_module(const std::filesystem::path& file) {
  ModuleCheck m;
  m.file = file.string();
  const detail::OpenedModule opened = detail::open_module(file);
  if (!opened.descriptor) {
    m.load_error = opened.error;
    return m;
  }
  const PluginDescriptor& d = *opened.descriptor;
  m.descriptor_read = true;
  m.abi_version = d.abi_version;
  m.verdict = check_descriptor(d);
  if (d.abi_version == kPluginAbiVersion) {
    m.fingerprint = d.fingerprint ? d.fingerprint : "";
    m.type = d.type_name ? d.type_name : "";
    m.summary = d.summary ? d.summary : "";
    m.kind = d.kind;
  }
  return m;
}

namespace detail {

OpenedModule open_module(const std::filesystem::path& file) {
  OpenedModule m;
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
  if (!m.library->has("taut_plugin_descriptor")) {
    m.error = "no taut_plugin_descriptor symbol (not a taut plugin?)";
    return m;
  }
  m.descriptor = &m.library->get<const PluginDescriptor>("taut_plugin_descriptor");
  return m;
}

}  // namespace detail

}  // namespace taut
