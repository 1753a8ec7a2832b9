// write_file_atomically and write_files_atomically (declared in
// plan_file.hpp): a reader of a target sees the old file or the new one,
// never a part, and a failed set of files leaves every old one in place.
#include "taut/io/plan_file.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <chrono>
#include <cstring>
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "taut/core/status.hpp"

namespace taut {

namespace {

std::string errno_text() { return std::strerror(errno); }

[[noreturn]] void cannot_write(const std::string& path, const std::string& why) {
  throw Error(Code::InputError, path + ": cannot write: " + why);
}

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

// Writes `text` to a fresh temporary file beside `path` (flushed to disk) and
// returns its name; throws "path: cannot write: why" and leaves nothing.
std::string write_temp_beside(const std::string& path, const std::string& text) {
  namespace fs = std::filesystem;
  const fs::path target(path);
  const fs::path folder = target.has_parent_path() ? target.parent_path() : fs::path(".");
  if (target.filename().empty()) cannot_write(path, "not a file name");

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
    if (fd < 0 && (errno != EEXIST || attempt >= 100)) cannot_write(path, errno_text());
  }
  const auto abandon = [&](const std::string& why) {
    if (fd >= 0) ::close(fd);
    ::unlink(temp.c_str());
    cannot_write(path, why);
  };
  if (!write_all(fd, text)) abandon(errno_text());
  if (::fsync(fd) != 0) abandon(errno_text());
  const int closed = ::close(fd);
  fd = -1;
  if (closed != 0) abandon(errno_text());
  return temp;
}

// Makes renames in the folder of `path` durable; a failure leaves complete files.
void sync_folder_of(const std::string& path) {
  const std::filesystem::path target(path);
  const std::filesystem::path folder = target.has_parent_path() ? target.parent_path() : ".";
  const int dir = ::open(folder.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (dir >= 0) {
    ::fsync(dir);
    ::close(dir);
  }
}

}  // namespace

void write_file_atomically(const std::string& path, const std::string& text) {
  const std::string temp = write_temp_beside(path, text);
  if (::rename(temp.c_str(), path.c_str()) != 0) {
    const std::string why = errno_text();
    ::unlink(temp.c_str());
    cannot_write(path, why);
  }
  sync_folder_of(path);
}

void write_files_atomically(const std::vector<std::pair<std::string, std::string>>& files) {
  namespace fs = std::filesystem;
  std::vector<std::string> temps, backups(files.size());
  std::size_t placed = 0;
  // Undoes everything: the files put in place get their old versions back.
  const auto roll_back = [&] {
    for (std::size_t i = 0; i < placed; ++i) {
      if (!backups[i].empty()) ::rename(backups[i].c_str(), files[i].first.c_str());
      else ::unlink(files[i].first.c_str());
    }
    for (std::size_t i = placed; i < files.size(); ++i)
      if (!backups[i].empty()) ::unlink(backups[i].c_str());
    for (std::size_t i = placed; i < temps.size(); ++i) ::unlink(temps[i].c_str());
  };
  try {
    for (const auto& [path, text] : files) {
      std::error_code ec;
      if (fs::is_directory(path, ec)) cannot_write(path, "is a directory");
    }
    for (const auto& [path, text] : files) temps.push_back(write_temp_beside(path, text));
    // Old versions stay reachable under a second name until every rename worked.
    for (std::size_t i = 0; i < files.size(); ++i) {
      std::error_code ec;
      if (!fs::exists(files[i].first, ec)) continue;
      const std::string backup = temps[i] + ".old";
      if (::link(files[i].first.c_str(), backup.c_str()) != 0) cannot_write(files[i].first, errno_text());
      backups[i] = backup;
    }
    for (; placed < files.size(); ++placed)
      if (::rename(temps[placed].c_str(), files[placed].first.c_str()) != 0)
        cannot_write(files[placed].first, errno_text());
  } catch (...) {
    roll_back();
    throw;
  }
  for (const std::string& b : backups)
    if (!b.empty()) ::unlink(b.c_str());
  for (const auto& f : files) sync_folder_of(f.first);
}

}  // namespace taut
