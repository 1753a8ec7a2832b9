#pragma once
// Running the real taut binary from the CLI tests: exit code and output, a
// per-test temporary folder, and the check every failed run must pass.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace cli_test {

namespace fs = std::filesystem;

struct CliRun {
  int code;
  std::string output;  // stdout and stderr, or stdout only for taut_split
  std::string errors;  // stderr (taut_split only)
};

inline std::string read_all(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// `taut <args>` through the shell; `redirect` is appended to the command.
inline CliRun run_shell(const std::string& args, const std::string& redirect) {
  const std::string cmd = std::string(TAUT_CLI) + " " + args + " " + redirect;
  FILE* p = popen(cmd.c_str(), "r");
  std::string out;
  char buf[4096];
  while (std::size_t n = fread(buf, 1, sizeof buf, p)) out.append(buf, n);
  const int status = pclose(p);
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, out, {}};
}

// stdout and stderr together.
inline CliRun taut(const std::string& args) { return run_shell(args, "2>&1"); }

// stdout in `output`, stderr in `errors`.
inline CliRun taut_split(const std::string& args, const std::string& stderr_file) {
  CliRun r = run_shell(args, "2>'" + stderr_file + "'");
  r.errors = read_all(stderr_file);
  return r;
}

class Cli : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("taut_cli_" + std::to_string(::getpid()) + "_" +
                                        ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string tmp(const std::string& name) const { return (dir_ / name).string(); }
  std::string write(const std::string& name, const std::string& text) const {
    std::ofstream(tmp(name), std::ios::binary) << text;
    return tmp(name);
  }
  fs::path dir_;
};

inline const std::string kFix = "tests/fixtures/cli/";
inline const std::string kMocks = TAUT_MOCK_PLUGIN_DIR;

// A failed run: the expected code, one line naming `where`, no output file.
inline void expect_clean_failure(const CliRun& r, int code, const std::string& where,
                                 const std::string& out) {
  EXPECT_EQ(r.code, code) << r.output;
  EXPECT_NE(r.output.find(where), std::string::npos) << r.output;
  EXPECT_EQ(std::count(r.output.begin(), r.output.end(), '\n'), 1) << r.output;
  EXPECT_FALSE(fs::exists(out)) << out;
}

}  // namespace cli_test
