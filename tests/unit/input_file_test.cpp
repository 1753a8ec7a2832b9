// One rule for every reader: only regular files are read (after symlinks),
// so a device or a FIFO is refused at once with one line naming the path
// (exit 30, 31 for a config), and the cancel flag stops a read.
#include "taut/io/input_file.hpp"

#include <fcntl.h>
#include <gtest/gtest.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <unistd.h>

#include <atomic>
#include <functional>
#include <string>
#include <thread>

#include "common/fifo_writer.hpp"
#include "common/io_helpers.hpp"
#include "taut/io/lorr.hpp"
#include "taut/io/movingai.hpp"
#include "taut/io/plan_file.hpp"
#include "taut/io/ros_map.hpp"
#include "taut/io/timed_tasks.hpp"
#include "taut/runtime/lifelong_config.hpp"
#include "taut/runtime/pipeline.hpp"
#include "taut/runtime/registry.hpp"

namespace taut {
namespace {

using test_support::TempDir;

const Grid& small_grid() {
  static const Grid g = parse_movingai_map("type octile\nheight 3\nwidth 5\nmap\n.....\n.@...\n.....\n", "g.map");
  return g;
}

struct Reader {
  const char* name;
  Code code;
  std::function<void(const std::string&)> read;
};

std::vector<Reader> readers() {
  static Registry registry;
  return {
      {"map", Code::InputError, [](const std::string& p) { read_movingai_map(p); }},
      {"ros map", Code::InputError, [](const std::string& p) { read_ros_map(p); }},
      {"scenario", Code::InputError, [](const std::string& p) { read_scenario(p); }},
      {"plan", Code::InputError, [](const std::string& p) { read_plan_file(p); }},
      {"lorr problem", Code::InputError, [](const std::string& p) { read_lorr_problem(p); }},
      {"lorr agents", Code::InputError, [](const std::string& p) { read_lorr_agents(p, small_grid()); }},
      {"lorr tasks", Code::InputError, [](const std::string& p) { read_lorr_tasks(p, small_grid()); }},
      {"timed tasks", Code::InputError, [](const std::string& p) { read_timed_tasks(p, small_grid()); }},
      {"pipeline", Code::ConfigError, [](const std::string& p) { Pipeline::from_file(p, registry); }},
      {"lifelong config", Code::ConfigError, [](const std::string& p) { load_lifelong_config(p, registry, {}); }},
      {"lifelong problem", Code::ConfigError, [](const std::string& p) { lifelong_default_problem(p); }},
  };
}

// The error `read` throws for `path`: its code and a one-line message that
// names the path and says it is not a regular file.
void expect_refused(const Reader& r, const std::string& path) {
  try {
    r.read(path);
    ADD_FAILURE() << r.name << ": read " << path;
  } catch (const Error& e) {
    const std::string what = e.what();
    EXPECT_EQ(e.code(), r.code) << r.name << ": " << what;
    EXPECT_NE(what.find(path), std::string::npos) << r.name << ": " << what;
    EXPECT_NE(what.find("not a regular file"), std::string::npos) << r.name << ": " << what;
    EXPECT_EQ(what.find('\n'), std::string::npos) << r.name << ": " << what;
  }
}

// A reader that read a device until memory ran out would fail here rather
// than take the machine: the address space is capped (each test runs in its
// own process).
// AddressSanitizer reserves terabytes of address space for its shadow
// memory, so a sanitized build runs these tests without the cap (the plain
// build keeps it).
#if defined(__SANITIZE_ADDRESS__)
constexpr bool kSanitized = true;
#else
constexpr bool kSanitized = false;
#endif

void cap_address_space() {
  if (kSanitized) return;
  const rlim_t cap = rlim_t{3} << 30;
  struct rlimit lim {cap, cap};
  ASSERT_EQ(::setrlimit(RLIMIT_AS, &lim), 0);
}

TEST(InputFile, EveryReaderRefusesDevZero) {
  cap_address_space();
  for (const Reader& r : readers()) expect_refused(r, "/dev/zero");
}

TEST(InputFile, EveryReaderRefusesASymlinkToADevice) {
  cap_address_space();
  TempDir dir("taut_input_link");
  const std::string link = dir.file("map.map");
  ASSERT_EQ(::symlink("/dev/zero", link.c_str()), 0);
  for (const Reader& r : readers()) expect_refused(r, link);
}

TEST(InputFile, EveryReaderRefusesAFifoWithoutWaitingForAWriter) {
  TempDir dir("taut_input_fifo");
  const test_support::FifoWriter fifo(dir.file("tasks.fifo"));
  for (const Reader& r : readers()) expect_refused(r, fifo.path());
}

TEST(InputFile, TheCheckAloneRefusesWithoutOpening) {
  TempDir dir("taut_input_check");
  const std::string fifo = dir.file("plan.fifo");
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  EXPECT_THROW(check_input_file("/dev/null"), Error);
  EXPECT_THROW(check_input_file(fifo, Code::ConfigError), Error);
  EXPECT_NO_THROW(check_input_file(dir.write("p.json", "{}")));
}

TEST(InputFile, ASymlinkToARegularFileIsRead) {
  TempDir dir("taut_input_regular");
  const std::string map = dir.write("m.map", "type octile\nheight 2\nwidth 3\nmap\n...\n.@.\n");
  const std::string link = dir.file("link.map");
  ASSERT_EQ(::symlink(map.c_str(), link.c_str()), 0);
  EXPECT_EQ(read_input_file(link), test_support::slurp(map));
  const Grid g = read_movingai_map(link);
  EXPECT_EQ(g.width(), 3);
  EXPECT_EQ(g.height(), 2);
}

TEST(InputFile, AFolderAndAMissingFileNameThePath) {
  TempDir dir("taut_input_folder");
  for (const std::string& path : {dir.path().string(), dir.file("absent.map")}) {
    try {
      read_input_file(path, Code::ConfigError);
      ADD_FAILURE() << path;
    } catch (const Error& e) {
      EXPECT_EQ(e.code(), Code::ConfigError);
      EXPECT_EQ(std::string(e.what()).rfind(path + ": cannot open: ", 0), 0u) << e.what();
    }
  }
}

TEST(InputFile, ARaisedCancelFlagStopsTheRead) {
  TempDir dir("taut_input_cancel");
  const std::string map = dir.write("m.map", "type octile\nheight 1\nwidth 1\nmap\n.\n");
  std::atomic<bool> cancel{true};
  set_input_cancel_flag(&cancel);
  try {
    read_movingai_map(map);
    ADD_FAILURE() << "read despite the cancel flag";
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), Code::Cancelled) << e.what();
    EXPECT_NE(std::string(e.what()).find(map), std::string::npos) << e.what();
  }
  cancel = false;
  EXPECT_EQ(read_movingai_map(map).width(), 1);
  set_input_cancel_flag(nullptr);
}

}  // namespace
}  // namespace taut
