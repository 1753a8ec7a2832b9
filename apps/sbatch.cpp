#include "sbatch.hpp"

#include <unistd.h>

#include <cctype>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "child_process.hpp"
#include "taut/core/status.hpp"

namespace taut::cli {

namespace {

namespace fs = std::filesystem;

// The first executable `name` on PATH, or "".
std::string on_path(const std::string& name) {
  const char* path = std::getenv("PATH");
  std::istringstream dirs(path ? path : "");
  for (std::string dir; std::getline(dirs, dir, ':');) {
    const std::string candidate = (fs::path(dir.empty() ? "." : dir) / name).string();
    if (::access(candidate.c_str(), X_OK) == 0 && fs::is_regular_file(candidate)) return candidate;
  }
  return {};
}

std::string last_line(const std::string& text) {
  std::string last;
  std::istringstream in(text);
  for (std::string l; std::getline(in, l);)
    if (!l.empty()) last = l;
  return last;
}

[[noreturn]] void fail(const std::string& why) { throw Error(Code::UsageError, "bench: --submit: " + why); }

}  // namespace

std::string sbatch(const std::vector<std::string>& args, const std::string& script, const std::string& log_path) {
  const std::string exe = on_path("sbatch");
  if (exe.empty())
    fail("sbatch is not on PATH (submit from a Slurm login node, or drop --submit and submit the scripts yourself)");
  std::vector<std::string> argv{exe, "--parsable"};
  argv.insert(argv.end(), args.begin(), args.end());
  argv.push_back(script);
  ChildExit result;
  {
    ChildSet child;
    child.spawn(0, argv, log_path, 120.0);
    while (child.running() > 0)
      for (const ChildExit& e : child.wait(std::chrono::milliseconds(250))) result = e;
  }
  std::ifstream in(log_path, std::ios::binary);
  std::ostringstream ss;
  ss << in.rdbuf();
  const std::string output = ss.str();
  std::error_code ec;
  fs::remove(log_path, ec);
  if (result.timed_out) fail("sbatch " + script + " did not answer in 120 s");
  if (result.exit_code != 0) {
    const std::string said = last_line(output);
    fail("sbatch " + script + " failed (" +
         (result.signal ? "signal " + std::to_string(result.signal) : "exit " + std::to_string(result.exit_code)) +
         ")" + (said.empty() ? "" : ": " + said));
  }
  // --parsable prints "ID" or "ID;CLUSTER" (warnings may come first).
  std::istringstream lines(output);
  for (std::string l; std::getline(lines, l);) {
    const std::string id = l.substr(0, l.find(';'));
    if (!id.empty() && id.find_first_not_of("0123456789") == std::string::npos) return id;
  }
  fail("sbatch " + script + " printed no job id: '" + last_line(output) + "'");
}

}  // namespace taut::cli
