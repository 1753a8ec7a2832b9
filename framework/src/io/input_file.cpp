#include "taut/io/input_file.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "taut/io/memory_limit.hpp"

namespace taut {

namespace {

std::atomic<const std::atomic<bool>*> g_cancel{nullptr};

bool cancelled() {
  const std::atomic<bool>* flag = g_cancel.load(std::memory_order_relaxed);
  return flag != nullptr && flag->load(std::memory_order_relaxed);
}

const char* kind_of(mode_t mode) {
  if (S_ISCHR(mode)) return "a character device";
  if (S_ISBLK(mode)) return "a block device";
  if (S_ISFIFO(mode)) return "a FIFO";
  if (S_ISSOCK(mode)) return "a socket";
  return "not a file";
}

// Refuses what is not a regular file; `st` as stat() or fstat() saw it.
void require_regular(const std::string& path, const struct stat& st, Code code) {
  if (S_ISDIR(st.st_mode)) throw Error(code, path + ": cannot open: is a directory");
  if (!S_ISREG(st.st_mode))
    throw Error(code, path + ": not a regular file (" + kind_of(st.st_mode) + "); give a file");
}

class Fd {
 public:
  explicit Fd(int fd) : fd_(fd) {}
  ~Fd() {
    if (fd_ >= 0) ::close(fd_);
  }
  Fd(const Fd&) = delete;
  Fd& operator=(const Fd&) = delete;
  int get() const { return fd_; }

 private:
  int fd_;
};

}  // namespace

void set_input_cancel_flag(const std::atomic<bool>* flag) { g_cancel.store(flag, std::memory_order_relaxed); }

void check_input_file(const std::string& path, Code code) {
  // stat() before open(): opening a FIFO waits for a writer, and opening a
  // device may act on it.
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0) throw Error(code, path + ": cannot open: " + std::strerror(errno));
  require_regular(path, st, code);
}

std::string read_input_file(const std::string& path, Code code) {
  const auto fail = [&](const std::string& what) { throw Error(code, path + ": " + what); };
  if (cancelled()) throw Error(Code::Cancelled, path + ": cancelled before reading");
  check_input_file(path, code);
  struct stat st {};
  const Fd fd(::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_NOCTTY | O_CLOEXEC));
  if (fd.get() < 0) fail(std::string("cannot open: ") + std::strerror(errno));
  if (::fstat(fd.get(), &st) != 0) fail(std::string("cannot read: ") + std::strerror(errno));
  require_regular(path, st, code);  // the path may have changed since stat()
  check_memory(path, std::uint64_t(st.st_size), "the file's text");

  std::string text;
  text.reserve(std::size_t(st.st_size));
  constexpr std::size_t kChunk = std::size_t{1} << 20;
  std::string chunk(kChunk, '\0');
  while (true) {
    if (cancelled()) throw Error(Code::Cancelled, path + ": cancelled while reading");
    const ssize_t n = ::read(fd.get(), chunk.data(), kChunk);
    if (n < 0) {
      if (errno == EINTR) continue;
      fail(std::string("cannot read: ") + std::strerror(errno));
    }
    if (n == 0) break;
    text.append(chunk.data(), std::size_t(n));
    // A file that grows while it is read is held to the same limit.
    if (text.size() > std::size_t(st.st_size)) check_memory(path, text.size(), "the file's text");
  }
  return text;
}

}  // namespace taut
