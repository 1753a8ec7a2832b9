#pragma once
// Whether this taut would load a plugin module, and why not: what the
// registry decides for every taut_*.so and what `taut plugins --check` prints.
//
// The ABI rule. A module is refused when
//   - its descriptor's plugin ABI version differs from kPluginAbiVersion (the
//     interfaces or the descriptor changed layout; nothing else is read), or
//   - its build fingerprint differs in a field that changes the binary
//     interface: taut major.minor, the C++ standard library (libstdc++ or
//     libc++), libstdc++'s dual string ABI, libstdc++ debug containers, and
//     the versions of spdlog and Eigen (spdlog::logger and Eigen types are
//     part of the plugin interface), or
//   - its kind is unknown, or its type name is empty or has control characters.
// The compiler and the -std level are reported but need not match: GCC and
// Clang both follow the Itanium C++ ABI, so a Clang-built plugin against
// libstdc++ loads into a GCC-built taut.
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "taut/plugin/descriptor.hpp"

namespace taut {

struct FingerprintCheck {
  std::string refusal;             // empty iff compatible
  std::vector<std::string> notes;  // harmless differences ("compiler clang-14.0 vs gcc-12.2")
};

// Compares a descriptor with this framework (ABI version, fingerprint, kind,
// type name, create function).
TAUT_API FingerprintCheck check_descriptor(const PluginDescriptor& descriptor);

struct ModuleCheck {
  std::string file;
  std::string load_error;  // the file was refused, or the module could not be loaded or make an instance
  bool descriptor_read = false;
  std::uint32_t abi_version = 0;
  // The rest is read only when the ABI version matches (its layout is known).
  std::string fingerprint, type, summary;
  int kind = 0;
  FingerprintCheck verdict;
  bool loadable() const { return load_error.empty() && verdict.refusal.empty(); }
  std::string reason() const { return load_error.empty() ? verdict.refusal : load_error; }
};

// Reads `file`'s descriptor without running its code (the ELF checks are in
// the registry's module reader: size, machine, class, pointers into the
// module), checks it, and only then loads the module with immediate binding
// and creates one instance, in a forked child process: a module whose
// initialisation crashes, calls exit() or hangs (60 s) is refused with what
// happened, and this process runs none of its code. Fork from a program with
// one thread (as `taut plugins --check` is): the child calls dlopen.
TAUT_API ModuleCheck check_module(const std::filesystem::path& file);

}  // namespace taut
