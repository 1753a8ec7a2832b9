#pragma once
// How a shared object declares a plugin. Each plugin module exports one
// plain C symbol, `taut_plugin_descriptor`, which the registry reads and
// checks (ABI version, build fingerprint, kind) before it creates anything:
//
//   class MyResolver : public taut::ConflictResolver { ... };
//   TAUT_REGISTER_PLUGIN(MyResolver, "my_resolver", "one line on what it does")
//
// Put the registration at the bottom of the plugin's main .cpp.
//
// taut reads the descriptor from the module's file before it loads the module
// (so that listing plugins, or a pipeline that does not use this one, runs
// none of its code), and checks that each pointer points into the module. So
// the descriptor must be constant data of the module: string literals and a
// function of the module, as TAUT_REGISTER_PLUGIN writes it (under C++20 the
// compiler checks this with constinit). A descriptor filled in at run time,
// or pointing into another library, is refused.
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

#if defined(__cpp_constinit)
#define TAUT_PLUGIN_CONSTINIT constinit
#else
#define TAUT_PLUGIN_CONSTINIT
#endif

#define TAUT_REGISTER_PLUGIN(CLASS, TYPE_NAME, SUMMARY)                                   \
  extern "C" BOOST_SYMBOL_EXPORT const ::taut::PluginDescriptor taut_plugin_descriptor;   \
  extern "C" BOOST_SYMBOL_EXPORT TAUT_PLUGIN_CONSTINIT const ::taut::PluginDescriptor       \
      taut_plugin_descriptor = {                                                          \
      ::taut::kPluginAbiVersion, TAUT_BUILD_FINGERPRINT,                                  \
      static_cast<int>(CLASS::kKind), TYPE_NAME, SUMMARY,                                 \
      []() -> ::taut::Plugin* { return new CLASS(); }};
