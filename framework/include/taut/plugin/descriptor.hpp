#pragma once
// How a shared object declares a plugin. Each plugin module exports one
// plain C symbol, `taut_plugin_descriptor`, which the registry reads and
// checks (ABI version, build fingerprint, kind) before it creates anything:
//
//   class MyResolver : public taut::ConflictResolver { ... };
//   TAUT_REGISTER_PLUGIN(MyResolver, "my_resolver", "one line on what it does")
//
// Put the registration at the bottom of the plugin's main .cpp.
#include <cstdint>

#include <boost/config.hpp>

#include "taut/plugin/plugin.hpp"
#include "taut/version.hpp"

namespace taut {

// Bumped whenever a public interface or the descriptor changes layout.
inline constexpr std::uint32_t kPluginAbiVersion = 2;  // 2: Query::lanes, ValidatorOptions lanes and deadline

extern "C" {
struct PluginDescriptor {
  std::uint32_t abi_version;  // first, so any version can read it
  const char* fingerprint;    // TAUT_BUILD_FINGERPRINT of the build
  int kind;                   // a PluginKind
  const char* type_name;      // the `type = "..."` of pipeline tables
  const char* summary;
  Plugin* (*create)();        // a new instance; the caller owns it
};
}

}  // namespace taut

#define TAUT_PLUGIN_DESCRIPTOR_SYMBOL taut_plugin_descriptor

#define TAUT_REGISTER_PLUGIN(CLASS, TYPE_NAME, SUMMARY)                                   \
  extern "C" BOOST_SYMBOL_EXPORT const ::taut::PluginDescriptor taut_plugin_descriptor;   \
  extern "C" BOOST_SYMBOL_EXPORT const ::taut::PluginDescriptor taut_plugin_descriptor = { \
      ::taut::kPluginAbiVersion, TAUT_BUILD_FINGERPRINT,                                  \
      static_cast<int>(CLASS::kKind), TYPE_NAME, SUMMARY,                                 \
      []() -> ::taut::Plugin* { return new CLASS(); }};
