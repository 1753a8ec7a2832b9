#pragma once
// Runs the built taut command line and captures what it prints.
#include <sys/wait.h>

#include <cstdio>
#include <string>

namespace taut::test_support {

struct CliRun {
  int code;
  std::string output;  // stdout and stderr
};

inline CliRun run_command(const std::string& command) {
  FILE* p = popen((command + " 2>&1").c_str(), "r");
  std::string out;
  char buf[4096];
  while (std::size_t n = fread(buf, 1, sizeof buf, p)) out.append(buf, n);
  const int status = pclose(p);
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, out};
}

#ifdef TAUT_CLI
inline CliRun run_taut(const std::string& args) { return run_command(std::string(TAUT_CLI) + " " + args); }
#endif

}  // namespace taut::test_support
