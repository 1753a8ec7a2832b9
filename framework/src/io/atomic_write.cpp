// write_file_atomically (declared in plan_file.hpp): a reader of `path` sees
// the old file or the new one, never a part.
#include "taut/io/plan_file.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <chrono>
#include <cstring>
#include <filesystem>
#include <string>

#include "taut/core/status.hpp"

namespace taut {

namespace {

std::string errno_text() { return std::strerror(errno); }

bool write_all(int fd, const std::string& text) {
  const char* p = text.data();
  std::size_t left = text.size();
  while (left > 0) {
    const ssize_t n = ::write(fd, p, left);
    if (n < 0) {
      if (errno == EINTR) continue;
      return false;
    }
    p += n;
    left -= static_cast<std::size_t>(n);
  }
  return true;
}

}  // namespace

void write_file_atomically(const std::string& path, const std::string& text) {
  namespace fs = std::filesystem;
  const fs::path target(path);
  const fs::path folder = target.has_parent_path() ? target.parent_path() : fs::path(".");
  const auto fail = [&](const std::string& why) {
    throw Error(Code::InputError, path + ": cannot write: " + why);
  };
  if (target.filename().empty()) fail("not a file name");

  // A fresh name beside the target; O_EXCL makes it ours alone.
  static std::atomic<unsigned> counter{0};
  std::string temp;
  int fd = -1;
  for (int attempt = 0; fd < 0; ++attempt) {
    const auto tick = std::chrono::steady_clock::now().time_since_epoch().count();
    std::string name = ".";
    name += target.filename().string();
    name += ".tmp";
    for (const auto part : {static_cast<long long>(::getpid()), static_cast<long long>(counter++),
                            static_cast<long long>(tick % 1000000)}) {
      name += '.';
      name += std::to_string(part);
    }
    temp = (folder / name).string();
    fd = ::open(temp.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
    if (fd < 0 && (errno != EEXIST || attempt >= 100)) fail(errno_text());
  }
  const auto abandon = [&](const std::string& why) {
    if (fd >= 0) ::close(fd);
    ::unlink(temp.c_str());
    fail(why);
  };
  if (!write_all(fd, text)) abandon(errno_text());
  if (::fsync(fd) != 0) abandon(errno_text());
  const int closed = ::close(fd);
  fd = -1;
  if (closed != 0) abandon(errno_text());
  if (::rename(temp.c_str(), path.c_str()) != 0) abandon(errno_text());
  // Make the rename itself durable; a failure here leaves a complete file.
  const int dir = ::open(folder.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (dir >= 0) {
    ::fsync(dir);
    ::close(dir);
  }
}

}  // namespace taut
