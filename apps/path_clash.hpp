#pragma once
// An output that would overwrite one of the command's own inputs, or two
// outputs that name one file, is a usage error (exit 33) caught before
// anything runs. Files are compared by identity (device and inode) when
// both exist, else by their resolved paths (symbolic links followed), so
// `./a.map`, `dir/../a.map` and a link to it are all the same file. A device
// or FIFO (/dev/null, /dev/stdout) may be named by several outputs.
#include <string>
#include <vector>

namespace taut::cli {

// A file named on the command line: the flag (or what it is, "the problem's
// agents file") and the path.
struct NamedPath {
  std::string flag, path;
};

// True iff `a` and `b` are the same file (see above).
bool same_file(const std::string& a, const std::string& b);

// Throws Error(UsageError) "COMMAND: --out F would overwrite an input, --map M" or
// "COMMAND: --out and --csv name the same file F". Empty paths are skipped.
void refuse_path_clashes(const std::string& command, const std::vector<NamedPath>& outputs,
                         const std::vector<NamedPath>& inputs);

}  // namespace taut::cli
