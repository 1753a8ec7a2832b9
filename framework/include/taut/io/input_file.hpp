#pragma once
// How every reader opens an input file (maps, scenarios, configs, plans,
// LoRR problems, agents and task files, OctoMap files): one rule.
//
// Only a regular file is read, after symbolic links are resolved. A device
// (/dev/zero, a terminal), a FIFO or a socket is refused before it is opened:
// such a path has no size to check and may never end. The size is checked
// against the memory limit (taut/io/memory_limit.hpp) before anything is
// read, and the read stops with Error(Cancelled) when the cancel flag is
// raised (Ctrl-C in the CLI).
#include <atomic>
#include <string>

#include "taut/core/export.hpp"
#include "taut/core/status.hpp"

namespace taut {

// The whole file. Throws Error(`code`, "<path>: ...") for a missing path, a
// folder, anything that is not a regular file, a file too large for the
// memory limit and a read error; Error(Cancelled) when the cancel flag rises.
// Readers of configs pass Code::ConfigError, the others Code::InputError.
TAUT_API std::string read_input_file(const std::string& path, Code code = Code::InputError);

// The same refusals without reading, for a reader that streams the file
// itself (call it before opening): missing path, folder, not a regular file.
TAUT_API void check_input_file(const std::string& path, Code code = Code::InputError);

// The flag that cancels reads in progress (nullptr: none). The CLI sets its
// Ctrl-C flag here; a program embedding taut may set its own.
TAUT_API void set_input_cancel_flag(const std::atomic<bool>* flag);

}  // namespace taut
