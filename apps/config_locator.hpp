#pragma once
// Finds the bundled configs/ folder for default pipeline files.
#include <string>

namespace taut::cli {

// `name` (e.g. "default.toml") in ./configs, <exe>/../share/taut/configs or
// the source tree the binary was built from; the first that exists, else
// "configs/<name>".
std::string locate_config(const std::string& name);

}  // namespace taut::cli
