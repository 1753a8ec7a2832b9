#pragma once
// Child processes for `taut bench`: fork/exec with stdout and stderr sent to
// a file, a wall-clock kill deadline, a resident-memory cap (checked at every
// wait, so a child may overshoot it by what it allocates in between), and the
// exit status with the child's peak memory (wait4's rusage). SIGCHLD is blocked while a ChildSet lives so
// the parent can sleep until a child ends (sigtimedwait), with no polling lag.
#include <sys/types.h>

#include <chrono>
#include <csignal>
#include <string>
#include <vector>

namespace taut::cli {

struct ChildExit {
  int id = 0;               // the id given to spawn
  int exit_code = -1;       // when it exited
  int signal = 0;           // when a signal ended it
  bool timed_out = false;   // killed by us at its deadline
  bool over_memory = false; // killed by us over its memory cap
  double wall_ms = 0.0;
  double peak_rss_mb = 0.0;
};

class ChildSet {
 public:
  using Clock = std::chrono::steady_clock;
  ChildSet();
  ~ChildSet();  // kills (SIGKILL) and reaps whatever still runs
  ChildSet(const ChildSet&) = delete;
  ChildSet& operator=(const ChildSet&) = delete;

  // Starts `argv[0]` with `argv`; stdin from /dev/null, stdout and stderr to
  // `log_path`. `kill_after` <= 0: no deadline; `max_rss_mb` <= 0: no memory
  // cap. Throws Error(InternalError) if fork fails; an exec failure is an exit
  // code of 127.
  void spawn(int id, const std::vector<std::string>& argv, const std::string& log_path,
             double kill_after_seconds, double max_rss_mb = 0.0);
  std::size_t running() const { return children_.size(); }

  // Kills children past their deadline or memory cap, then waits at most `max_wait` for one
  // to end (returns early on a signal such as SIGINT). Returns those that ended.
  std::vector<ChildExit> wait(std::chrono::milliseconds max_wait);
  // Sends `sig` to every running child.
  void signal_all(int sig);
  // Kills every child still running `seconds` from now (at the latest).
  void kill_all_after(double seconds);

 private:
  struct Child {
    pid_t pid;
    int id;
    Clock::time_point started, deadline;
    bool has_deadline, killed;
    double max_rss_mb;
    bool over_memory;
  };
  std::vector<Child> children_;
  sigset_t old_mask_;
};

}  // namespace taut::cli
