// Devices and FIFOs given to the CLI's readers: refused at once with one line
// naming the path, exit 30 (31 for a config). Each command runs under a
// timeout and an address-space cap, so that a reader that read a device
// would fail here (killed: 124, out of memory) instead of hanging the suite.
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <string>

#include "common/cli_run.hpp"

namespace fs = std::filesystem;

namespace {

using taut::test_support::CliRun;

class InputFileCli : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("taut_input_cli_" + std::to_string(::getpid()) + "_" +
                                        ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    fifo_ = tmp("input.fifo");
    ASSERT_EQ(::mkfifo(fifo_.c_str(), 0600), 0);
    map_ = tmp("m.map");
    std::ofstream(map_) << "type octile\nheight 3\nwidth 6\nmap\n......\n.@@...\n......\n";
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string tmp(const std::string& name) const { return (dir_ / name).string(); }

  // `taut <args>`: 60 s at most, 3 GiB of address space.
  static CliRun taut(const std::string& args) {
    // AddressSanitizer's shadow memory needs far more address space than the
    // cap: a sanitized build runs without it.
#if defined(__SANITIZE_ADDRESS__)
    const std::string cap;
#else
    const std::string cap = "ulimit -v 3145728; ";
#endif
    return taut::test_support::run_command(cap + "timeout 60 " + std::string(TAUT_CLI) + " " + args);
  }
  void expect_refused(const std::string& args, int code, const std::string& path) {
    const CliRun r = taut(args + " --out " + tmp("out.json"));
    EXPECT_EQ(r.code, code) << args << "\n" << r.output;
    EXPECT_NE(r.output.find(path + ": not a regular file"), std::string::npos) << args << "\n" << r.output;
    EXPECT_EQ(std::count(r.output.begin(), r.output.end(), '\n'), 1) << r.output;
    EXPECT_FALSE(fs::exists(tmp("out.json")));
  }

  fs::path dir_;
  std::string fifo_, map_;
};

TEST_F(InputFileCli, PlanRefusesADeviceOrAFifoAsItsMap) {
  expect_refused("plan --map /dev/zero --random 5 -q", 30, "/dev/zero");
  expect_refused("plan --map " + fifo_ + " --random 5 -q", 30, fifo_);
}

TEST_F(InputFileCli, PlanRefusesADeviceOrAFifoAsItsScenarioOrConfig) {
  expect_refused("plan --map " + map_ + " --scen /dev/zero --agents 2 -q", 30, "/dev/zero");
  expect_refused("plan --map " + map_ + " --random 2 --config " + fifo_ + " -q", 31, fifo_);
}

TEST_F(InputFileCli, RunRefusesADeviceOrAFifoAsAnyOfItsInputs) {
  expect_refused("run --problem /dev/zero -q", 30, "/dev/zero");
  expect_refused("run --problem " + fifo_ + " -q", 30, fifo_);
  expect_refused("run --map " + map_ + " --agents 2 --tasks " + fifo_ + " --steps 3 -q", 30, fifo_);
  expect_refused("run --map " + map_ + " --agents 2 --tasks random --config /dev/zero --steps 3 -q", 31,
                 "/dev/zero");
}

TEST_F(InputFileCli, ValidateAndRenderRefuseADeviceOrAFifoAsThePlanOrTheEvents) {
  for (const std::string& args : {"validate " + fifo_ + " --map " + map_, "validate /dev/zero --map " + map_,
                                   "render " + fifo_ + " --map " + map_ + " --out " + tmp("p.svg")}) {
    const CliRun r = taut(args);
    EXPECT_EQ(r.code, 30) << args << "\n" << r.output;
    EXPECT_NE(r.output.find(": not a regular file"), std::string::npos) << args << "\n" << r.output;
  }
  EXPECT_FALSE(fs::exists(tmp("p.svg")));
}

}  // namespace
