#pragma once
// Opening a plugin module: shared by the registry and check_module(). Only a
// module whose file read_module_file() accepted is opened, so dlopen sees a
// complete ELF file of this machine.
#include <vector>  // before Boost.DLL in std::filesystem mode

#include <filesystem>
#include <memory>
#include <string>

#include <boost/dll/shared_library.hpp>

#include "module_file.hpp"
#include "taut/plugin/descriptor.hpp"

namespace taut::detail {

struct OpenedModule {
  std::shared_ptr<boost::dll::shared_library> library;
  const PluginDescriptor* descriptor = nullptr;
  std::string error;  // "cannot be loaded: ..." or why the loaded descriptor is not the file's
};

// dlopen with RTLD_NOW (unresolved symbols fail here, not at the plugin's first
// call; this runs the module's constructors), then the descriptor symbol, which
// must sit where the file says and hold the pointers read from the file
// (relocated by the load address): what check_descriptor() was shown is what
// the registry uses, and nothing is dereferenced that was not checked.
OpenedModule open_module(const std::filesystem::path& file, const ModuleFile& expected);

}  // namespace taut::detail
