#pragma once
// Writing an output file so that a reader never sees a part of it and a
// failed or interrupted write leaves the old file as it was. Every taut
// writer goes through here:
//   - a regular file (or a new name) is written to a temporary file beside
//     it, `.NAME.tmp.PID.N`, flushed to disk (fsync), renamed over the
//     target, and the folder is flushed (fsync) so the rename lasts;
//   - a symbolic link is followed: the file it names is written, the link
//     stays (a dangling link creates its target, as the shell's `>` does);
//   - a path that exists and is not a regular file (a device such as
//     /dev/null, a FIFO) is written in place, as the shell's `>` does, and
//     never replaced by a regular file; such a write is not atomic;
//   - a directory is refused;
//   - temporary files of the target left by a writer that was killed (their
//     PID no longer runs) are removed when the next write to it starts.
// Errors throw Error(InputError) "PATH: cannot write: WHY".
#include <cstddef>
#include <string>
#include <utility>
#include <vector>

#include "taut/core/export.hpp"

namespace taut {

TAUT_API void write_files_atomically(const std::vector<std::pair<std::string, std::string>>& files);

// One output being written: bytes go to the temporary file (or, for a
// device or FIFO, straight to it); commit() puts the file in place.
// Destroying an uncommitted AtomicWrite removes the temporary file and
// leaves the target untouched.
class TAUT_API AtomicWrite {
 public:
  explicit AtomicWrite(const std::string& path);
  ~AtomicWrite();
  AtomicWrite(const AtomicWrite&) = delete;
  AtomicWrite& operator=(const AtomicWrite&) = delete;

  void write(const void* data, std::size_t n);
  void write(const std::string& text) { write(text.data(), text.size()); }
  // Flushes, renames into place and flushes the folder; once only.
  void commit();
  // Drops what was written; the target keeps its old content.
  void abandon();

  const std::string& path() const { return path_; }      // as given
  const std::string& target() const { return target_; }  // with symbolic links followed
  bool in_place() const { return in_place_; }             // a device or FIFO
  std::size_t bytes_written() const { return bytes_; }

 private:
  friend void write_files_atomically(const std::vector<std::pair<std::string, std::string>>& files);
  void flush();
  void seal();   // flushed, synced and closed; not in place yet
  void place();  // the rename
  [[noreturn]] void fail(const std::string& why);
  std::string path_, target_, temp_;
  std::string buffer_;
  int fd_ = -1;
  bool in_place_ = false;
  std::size_t bytes_ = 0;
};

// Writes `text` to `path` through an AtomicWrite.
TAUT_API void write_file_atomically(const std::string& path, const std::string& text);
// Writes several files all or nothing: each to a temporary file first, then
// renamed into place; if any step fails every target keeps its old content
// (or stays absent) and Error(InputError) names the file that failed.
// Devices and FIFOs among them are written in place once the others are ready.
TAUT_API void write_files_atomically(const std::vector<std::pair<std::string, std::string>>& files);

// `path` with symbolic links followed (also a dangling one: the name it
// points to), as AtomicWrite writes it. Throws Error(InputError) on a loop.
TAUT_API std::string resolve_output_path(const std::string& path);

}  // namespace taut
