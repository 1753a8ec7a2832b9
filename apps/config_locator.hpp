#pragma once
// Finds the bundled configs/ folder for default pipeline files.
#include <string>

namespace taut::cli {

// `name` (e.g. "default.toml") in <dir of the running taut>/<data dir>/configs
// (../share/taut/configs in an install and in the build tree, which links it to
// the sources' configs/), else in ./configs; the first that exists, else the
// installed path (so the error names where taut looked). No build path is
// compiled in: an installed taut works wherever its prefix is.
std::string locate_config(const std::string& name);

// <dir of the running taut>/<data dir> (../share/taut), or "" if unknown.
std::string data_dir();

}  // namespace taut::cli
