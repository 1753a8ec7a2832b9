#pragma once
// A plugin module read as a file, without loading it: no constructor of the
// module runs and nothing is mapped, so a truncated, foreign or hostile file
// can only be refused, never crash taut.
//
// What is checked, in this order: a regular file; the ELF magic; this build's
// byte order, machine (e_machine: an aarch64 module on x86-64 is "wrong
// architecture") and class (64-bit); a shared object; the program and section
// header tables and every loadable segment and section lie within the file
// (a truncated module would otherwise fault inside dlopen with SIGBUS).
//
// Then the exported `taut_plugin_descriptor` is found in the dynamic symbol
// table and read from its segment. Its pointers are link-time addresses
// resolved from the module's own relocations (RELATIVE relocations, and
// absolute ones against symbols the module defines); each must point into
// the module: strings into a readable segment and NUL-terminated there,
// `create` into an executable one. So the descriptor must be constant data
// of the module, which TAUT_REGISTER_PLUGIN makes it (a descriptor filled in
// by a constructor, or pointing into another library, is refused).
#include <cstdint>
#include <filesystem>
#include <string>

#include "taut/plugin/descriptor.hpp"

namespace taut::detail {

struct ModuleFile {
  std::string error;  // why the file is refused; empty if the descriptor was read
  std::uint32_t abi_version = 0;
  // The rest is read only when abi_version == kPluginAbiVersion (its layout is known).
  int kind = 0;
  std::string fingerprint, type, summary;
  // Link-time addresses (offsets from the module's load address); 0 for a null pointer.
  std::uint64_t descriptor_at = 0, fingerprint_at = 0, type_at = 0, summary_at = 0, create_at = 0;

  bool abi_matches() const { return error.empty() && abi_version == kPluginAbiVersion; }
  // The descriptor with its strings pointing here, for check_descriptor();
  // `create` is a placeholder that is null iff the module's is.
  PluginDescriptor view() const;
};

ModuleFile read_module_file(const std::filesystem::path& file);

}  // namespace taut::detail
