#pragma once
// Finds files shipped with taut: the bundled configs/ and apps/report/.
#include <string>

namespace taut::cli {

// `name` (e.g. "default.toml") in ./configs, <exe>/../share/taut/configs or
// the source tree the binary was built from; the first that exists, else
// "configs/<name>".
std::string locate_config(const std::string& name);

// `relative` (e.g. "apps/report/plots.py") under ., <exe>/../share/taut
// (without its first folder) or the source tree; the first that exists,
// else `relative`.
std::string locate_shipped(const std::string& relative);

}  // namespace taut::cli
