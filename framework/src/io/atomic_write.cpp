// AtomicWrite and the functions built on it (see atomic_write.hpp): the one
// "temporary file, fsync, rename, fsync the folder" of every taut writer.
#include "taut/io/atomic_write.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <csignal>
#include <cstring>
#include <filesystem>
#include <memory>

#include "taut/core/status.hpp"

namespace taut {

namespace fs = std::filesystem;

namespace {

constexpr std::size_t kBufferBytes = std::size_t(1) << 16;

std::string errno_text() { return std::strerror(errno); }

bool write_all(int fd, const char* p, std::size_t left) {
  while (left > 0) {
    const ssize_t n = ::write(fd, p, left);
    if (n < 0) {
      if (errno == EINTR) continue;
      return false;
    }
    if (n == 0) {  // a device that takes nothing: as good as full
      errno = ENOSPC;
      return false;
    }
    p += n;
    left -= static_cast<std::size_t>(n);
  }
  return true;
}

// ".NAME.tmp.": what the temporary files of NAME start with.
std::string temp_prefix(const std::string& name) {
  std::string prefix(1, '.');
  prefix.append(name).append(".tmp.");
  return prefix;
}

fs::path folder_of(const fs::path& target) { return target.has_parent_path() ? target.parent_path() : "."; }

// "." NAME ".tmp." then the writer's PID, then any number of ".DIGITS" and
// maybe ".old": the writer's PID, or 0 if `entry` is no temporary of NAME.
long temp_owner(const std::string& entry, const std::string& name) {
  const std::string prefix = temp_prefix(name);
  if (entry.compare(0, prefix.size(), prefix) != 0) return 0;
  std::string rest = entry.substr(prefix.size());
  if (rest.size() > 4 && rest.compare(rest.size() - 4, 4, ".old") == 0) rest.resize(rest.size() - 4);
  long pid = 0;
  bool first = true, digits = false;
  for (const char c : rest) {
    if (c == '.') {
      if (!digits) return 0;
      first = false;
      digits = false;
    } else if (c >= '0' && c <= '9') {
      if (first && pid < 100000000) pid = pid * 10 + (c - '0');
      digits = true;
    } else {
      return 0;
    }
  }
  return digits ? pid : 0;
}

// Removes the temporaries of `target` whose writer no longer runs (killed
// before it could clean up); those of live processes stay.
void remove_stale_temps(const fs::path& target) {
  const std::string name = target.filename().string();
  std::error_code ec;
  for (fs::directory_iterator it(folder_of(target), ec), end; !ec && it != end; it.increment(ec)) {
    const long pid = temp_owner(it->path().filename().string(), name);
    if (pid <= 0 || pid == long(::getpid())) continue;
    if (::kill(pid_t(pid), 0) == 0 || errno != ESRCH) continue;
    ::unlink(it->path().c_str());
  }
}

// Makes a rename in the folder of `target` durable; a failure leaves complete files.
void sync_folder_of(const std::string& target) {
  const int dir = ::open(folder_of(target).c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (dir >= 0) {
    ::fsync(dir);
    ::close(dir);
  }
}

}  // namespace

std::string resolve_output_path(const std::string& path) {
  fs::path p(path);
  for (int hops = 0; hops < 40; ++hops) {
    struct stat st {};
    if (::lstat(p.c_str(), &st) != 0 || !S_ISLNK(st.st_mode)) return p.string();
    std::error_code ec;
    const fs::path to = fs::read_symlink(p, ec);
    if (ec) return p.string();
    p = to.is_absolute() ? to : p.parent_path() / to;
  }
  throw Error(Code::InputError, path + ": cannot write: too many levels of symbolic links");
}

AtomicWrite::AtomicWrite(const std::string& path) : path_(path) {
  if (path.empty()) fail("no file name given");
  target_ = resolve_output_path(path);
  struct stat st {};
  const bool exists = ::stat(target_.c_str(), &st) == 0;
  if (exists && S_ISDIR(st.st_mode)) fail("is a directory");
  if (exists && !S_ISREG(st.st_mode)) {  // a device or FIFO: written in place, never replaced
    fd_ = ::open(target_.c_str(), O_WRONLY | O_CLOEXEC | O_NOCTTY);
    if (fd_ < 0) fail(errno_text());
    in_place_ = true;
    return;
  }
  const fs::path target(target_);
  if (target.filename().empty() || target.filename() == "." || target.filename() == "..")
    fail("not a file name");
  remove_stale_temps(target);
  // A fresh name beside the target; O_EXCL makes it ours alone.
  static std::atomic<unsigned> counter{0};
  const std::string stem = temp_prefix(target.filename().string()) + std::to_string(::getpid()) + ".";
  for (int attempt = 0; fd_ < 0; ++attempt) {
    temp_ = (folder_of(target) / (stem + std::to_string(counter++))).string();
    fd_ = ::open(temp_.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
    if (fd_ < 0 && (errno != EEXIST || attempt >= 100)) {
      temp_.clear();
      fail(errno_text());
    }
  }
  if (exists) (void)::fchmod(fd_, st.st_mode & 07777);  // a replaced file keeps its permissions
}

AtomicWrite::~AtomicWrite() { abandon(); }

void AtomicWrite::abandon() {
  if (fd_ >= 0) ::close(fd_);
  fd_ = -1;
  if (!temp_.empty()) ::unlink(temp_.c_str());
  temp_.clear();
  buffer_.clear();
}

void AtomicWrite::fail(const std::string& why) {
  abandon();
  throw Error(Code::InputError, path_ + ": cannot write: " + why);
}

void AtomicWrite::write(const void* data, std::size_t n) {
  if (fd_ < 0) throw Error(Code::InternalError, path_ + ": written after commit");
  const char* p = static_cast<const char*>(data);
  bytes_ += n;
  if (buffer_.size() + n < kBufferBytes) {
    buffer_.append(p, n);
    return;
  }
  flush();
  if (!write_all(fd_, p, n)) fail(errno_text());
}

void AtomicWrite::flush() {
  if (!write_all(fd_, buffer_.data(), buffer_.size())) fail(errno_text());
  buffer_.clear();
}

void AtomicWrite::seal() {
  if (fd_ < 0) throw Error(Code::InternalError, path_ + ": committed twice");
  flush();
  if (!in_place_ && ::fsync(fd_) != 0) fail(errno_text());
  const int closed = ::close(fd_);
  fd_ = -1;
  if (closed != 0) fail(errno_text());
}

void AtomicWrite::place() {
  if (::rename(temp_.c_str(), target_.c_str()) != 0) fail(errno_text());
  temp_.clear();
}

void AtomicWrite::commit() {
  seal();
  if (in_place_) return;
  place();
  sync_folder_of(target_);
}

void write_file_atomically(const std::string& path, const std::string& text) {
  AtomicWrite out(path);
  out.write(text);
  out.commit();
}

void write_files_atomically(const std::vector<std::pair<std::string, std::string>>& files) {
  std::vector<std::unique_ptr<AtomicWrite>> writes;
  for (const auto& [path, text] : files) {
    writes.push_back(std::make_unique<AtomicWrite>(path));
    writes.back()->write(text);
  }
  // The files renamed into place, each with its old version kept under a
  // second name until every rename worked (empty: there was none).
  std::vector<std::pair<std::string, std::string>> placed;
  const auto roll_back = [&] {
    for (const auto& [target, backup] : placed) {
      if (!backup.empty()) ::rename(backup.c_str(), target.c_str());
      else ::unlink(target.c_str());
    }
  };
  std::vector<std::string> backups(writes.size());
  try {
    for (std::size_t i = 0; i < writes.size(); ++i) {
      AtomicWrite& w = *writes[i];
      if (w.in_place_) continue;
      w.seal();
      if (::access(w.target_.c_str(), F_OK) != 0) continue;
      backups[i] = w.temp_ + ".old";
      if (::link(w.target_.c_str(), backups[i].c_str()) != 0) {
        backups[i].clear();
        w.fail(errno_text());
      }
    }
    for (auto& w : writes)
      if (w->in_place_) w->commit();
    for (std::size_t i = 0; i < writes.size(); ++i) {
      if (writes[i]->in_place_) continue;
      writes[i]->place();
      placed.emplace_back(writes[i]->target_, backups[i]);
    }
  } catch (...) {
    roll_back();
    for (const std::string& b : backups)
      if (!b.empty()) ::unlink(b.c_str());
    throw;
  }
  for (const std::string& b : backups)
    if (!b.empty()) ::unlink(b.c_str());
  for (const auto& [target, backup] : placed) sync_folder_of(target);
}

}  // namespace taut
