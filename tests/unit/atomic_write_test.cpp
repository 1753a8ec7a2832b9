// AtomicWrite: what a path is stays what it is (a link stays a link, a FIFO
// or a device is written in place), streamed writes, and the temporaries a
// killed writer left are removed by the next write.
#include "taut/io/atomic_write.hpp"

#include <gtest/gtest.h>
#include <fcntl.h>
#include <sys/stat.h>
#include <sys/sysmacros.h>
#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <csignal>
#include <filesystem>
#include <string>
#include <thread>

#include "common/io_helpers.hpp"
#include "taut/core/status.hpp"

namespace fs = std::filesystem;
using namespace taut;
using namespace taut::test_support;

namespace {

struct stat lstat_of(const std::string& path) {
  struct stat st {};
  EXPECT_EQ(::lstat(path.c_str(), &st), 0) << path;
  return st;
}

// Reads a FIFO on a thread of its own until the writer is done (opened
// without blocking, so a writer that replaced the FIFO leaves it empty, not hung).
class FifoReader {
 public:
  explicit FifoReader(const std::string& path) : fd_(::open(path.c_str(), O_RDONLY | O_NONBLOCK)) {
    EXPECT_GE(fd_, 0) << path;
    thread_ = std::thread([this] {
      char buf[4096];
      while (fd_ >= 0) {
        const ssize_t n = ::read(fd_, buf, sizeof buf);
        if (n > 0) text_.append(buf, std::size_t(n));
        else if (n == 0 && done_) break;
        else std::this_thread::sleep_for(std::chrono::milliseconds(1));
      }
    });
  }
  ~FifoReader() {
    done_ = true;
    thread_.join();
    if (fd_ >= 0) ::close(fd_);
  }
  // What was read, once the writer has closed.
  std::string text() {
    done_ = true;
    thread_.join();
    thread_ = std::thread([] {});
    return text_;
  }

 private:
  int fd_;
  std::atomic<bool> done_{false};
  std::string text_;
  std::thread thread_;
};

TEST(AtomicWrite, ASymbolicLinkIsFollowedAndStaysALink) {
  TempDir dir("taut_atomic");
  fs::create_directories(dir.path() / "real");
  const std::string target = dir.write("real/plan.json", "old\n");
  fs::create_symlink("real/plan.json", dir.path() / "link.json");
  write_file_atomically(dir.file("link.json"), "new\n");
  EXPECT_TRUE(S_ISLNK(lstat_of(dir.file("link.json")).st_mode));
  EXPECT_EQ(fs::read_symlink(dir.path() / "link.json"), fs::path("real/plan.json"));
  EXPECT_EQ(slurp(target), "new\n");
  // A link to a link, and a dangling link: the file at the end is written.
  fs::create_symlink("link.json", dir.path() / "link2.json");
  write_file_atomically(dir.file("link2.json"), "newer\n");
  EXPECT_EQ(slurp(target), "newer\n");
  fs::create_symlink("real/fresh.json", dir.path() / "dangling.json");
  write_file_atomically(dir.file("dangling.json"), "fresh\n");
  EXPECT_TRUE(S_ISLNK(lstat_of(dir.file("dangling.json")).st_mode));
  EXPECT_EQ(slurp(dir.file("real/fresh.json")), "fresh\n");
  EXPECT_EQ(dir.listing(), (std::vector<std::string>{"dangling.json", "link.json", "link2.json", "real"}));
}

TEST(AtomicWrite, AFifoIsWrittenInPlaceNeverReplaced) {
  TempDir dir("taut_atomic");
  const std::string fifo = dir.file("pipe");
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0644), 0);
  const ino_t inode = lstat_of(fifo).st_ino;
  {
    FifoReader reader(fifo);
    write_file_atomically(fifo, "through the pipe\n");
    EXPECT_EQ(reader.text(), "through the pipe\n");
  }
  // Through a link to it, streamed in pieces larger than the buffer.
  fs::create_symlink("pipe", dir.path() / "to_pipe");
  const std::string big(300000, 'x');
  {
    FifoReader reader(fifo);
    AtomicWrite out(dir.file("to_pipe"));
    EXPECT_TRUE(out.in_place());
    out.write(big.substr(0, 1000));
    out.write(big.substr(1000));
    out.commit();
    EXPECT_EQ(reader.text(), big);
  }
  EXPECT_TRUE(S_ISFIFO(lstat_of(fifo).st_mode));
  EXPECT_EQ(lstat_of(fifo).st_ino, inode);
  EXPECT_TRUE(S_ISLNK(lstat_of(dir.file("to_pipe")).st_mode));
  EXPECT_EQ(dir.listing(), (std::vector<std::string>{"pipe", "to_pipe"}));
}

TEST(AtomicWrite, ADeviceIsWrittenInPlaceAndAFullOneSaysSo) {
  TempDir dir("taut_atomic");
  // A null device of our own (where mknod is allowed), so the real one is never at stake.
  const std::string null = dir.file("null");
  if (::mknod(null.c_str(), S_IFCHR | 0666, makedev(1, 3)) == 0) {
    const ino_t inode = lstat_of(null).st_ino;
    write_file_atomically(null, "gone\n");
    EXPECT_TRUE(S_ISCHR(lstat_of(null).st_mode));
    EXPECT_EQ(lstat_of(null).st_ino, inode);
  }
  // The full device, through a link: the true reason, the link kept, nothing left over.
  fs::create_symlink("/dev/full", dir.path() / "full.json");
  try {
    write_file_atomically(dir.file("full.json"), "text\n");
    ADD_FAILURE() << "wrote to /dev/full";
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), Code::InputError);
    EXPECT_TRUE(contains(e.what(), dir.file("full.json") + ": cannot write: No space left on device")) << e.what();
  }
  EXPECT_TRUE(S_ISLNK(lstat_of(dir.file("full.json")).st_mode));
  for (const std::string& name : dir.listing()) EXPECT_TRUE(name == "null" || name == "full.json") << name;
}

TEST(AtomicWrite, AFolderIsRefused) {
  TempDir dir("taut_atomic");
  fs::create_directories(dir.path() / "out");
  try {
    write_file_atomically(dir.file("out"), "text");
    ADD_FAILURE() << "wrote over a folder";
  } catch (const Error& e) {
    EXPECT_TRUE(contains(e.what(), "is a directory")) << e.what();
  }
  EXPECT_TRUE(fs::is_directory(dir.path() / "out"));
}

TEST(AtomicWrite, TemporariesOfAKilledWriterAreRemovedByTheNextWrite) {
  TempDir dir("taut_atomic");
  const std::string path = dir.write("plan.json", "old\n");
  const std::string other = dir.write("other.json", "other\n");
  // A writer killed half-way: its temporary stays behind.
  auto killed_writer = [](const std::string& target) {
    const pid_t pid = ::fork();
    if (pid == 0) {
      AtomicWrite out(target);
      out.write(std::string(100000, 'p'));
      ::raise(SIGKILL);
      _exit(0);
    }
    int status = 0;
    ::waitpid(pid, &status, 0);
    EXPECT_TRUE(WIFSIGNALED(status));
  };
  killed_writer(path);
  killed_writer(other);
  // A temporary of a writer that still runs (our parent) must stay.
  const std::string live = dir.write(".plan.json.tmp." + std::to_string(::getppid()) + ".0", "busy");
  std::vector<std::string> before = dir.listing();
  ASSERT_EQ(before.size(), 5u);  // two temporaries of dead writers, the live one, two files
  EXPECT_EQ(slurp(path), "old\n");
  write_file_atomically(path, "new\n");
  EXPECT_EQ(slurp(path), "new\n");
  std::vector<std::string> after = dir.listing();
  ASSERT_EQ(after.size(), 4u) << "only the dead writer's temporary of plan.json goes";
  EXPECT_NE(std::find(after.begin(), after.end(), fs::path(live).filename().string()), after.end());
  std::size_t of_other = 0;
  for (const std::string& n : after) of_other += n.rfind(".other.json.tmp.", 0) == 0;
  EXPECT_EQ(of_other, 1u);
}

TEST(AtomicWrite, AnAbandonedWriteKeepsTheOldFileAndItsMode) {
  TempDir dir("taut_atomic");
  const std::string path = dir.write("run.csv", "old\n");
  fs::permissions(path, fs::perms::owner_read | fs::perms::owner_write);
  {
    AtomicWrite out(path);
    out.write(std::string(200000, 'a'));
  }  // never committed
  EXPECT_EQ(slurp(path), "old\n");
  EXPECT_EQ(dir.listing(), std::vector<std::string>{"run.csv"});
  AtomicWrite out(path);
  out.write("a,b\n");
  out.write(std::string(100000, 'b'));
  out.commit();
  EXPECT_EQ(slurp(path), "a,b\n" + std::string(100000, 'b'));
  EXPECT_EQ(fs::status(path).permissions(), fs::perms::owner_read | fs::perms::owner_write);
  EXPECT_EQ(dir.listing(), std::vector<std::string>{"run.csv"});
}

TEST(AtomicWrite, ASetOfFilesFollowsLinksToo) {
  TempDir dir("taut_atomic");
  fs::create_directories(dir.path() / "maps");
  fs::create_symlink("maps/a.map", dir.path() / "a.map");
  write_files_atomically({{dir.file("a.map"), "map\n"}, {dir.file("a.json"), "json\n"}});
  EXPECT_TRUE(S_ISLNK(lstat_of(dir.file("a.map")).st_mode));
  EXPECT_EQ(slurp(dir.file("maps/a.map")), "map\n");
  EXPECT_EQ(slurp(dir.file("a.json")), "json\n");
  EXPECT_EQ(dir.listing(), (std::vector<std::string>{"a.json", "a.map", "maps"}));
}

}  // namespace
