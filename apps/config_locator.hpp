#pragma once
// Finds files shipped with taut: the bundled configs/ and apps/report/.
#include <string>

namespace taut::cli {

// `name` (e.g. "default.toml") in <dir of the running taut>/<data dir>/configs
// (../share/taut/configs in an install and in the build tree, which links it to
// the sources' configs/), else in ./configs; the first that exists, else the
// installed path (so the error names where taut looked). No build path is
// compiled in: an installed taut works wherever its prefix is.
std::string locate_config(const std::string& name);

// A --config argument: a path as given, or a bundled config's name (no '/'
// and no .toml, e.g. "raw") located like locate_config(name + ".toml"), as
// bench's --config takes them. A name that is neither stays as given, so the
// error names it.
std::string locate_named_config(const std::string& name_or_path);

// <dir of the running taut>/<data dir> (../share/taut), or "" if unknown.
std::string data_dir();

// `relative` (e.g. "apps/report/plots.py") under . or the data dir
// (without its first folder, e.g. <data dir>/report/plots.py); the first that exists,
// else `relative`.
std::string locate_shipped(const std::string& relative);

}  // namespace taut::cli
