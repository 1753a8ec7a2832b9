#include "child_process.hpp"

#include <fcntl.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>

#include "taut/core/status.hpp"

namespace taut::cli {

namespace {

sigset_t chld_set() {
  sigset_t s;
  sigemptyset(&s);
  sigaddset(&s, SIGCHLD);
  return s;
}

// The resident memory of a running process in MB, from /proc/PID/statm; 0 if unknown.
double resident_mb(pid_t pid) {
  char path[40];
  std::snprintf(path, sizeof path, "/proc/%d/statm", static_cast<int>(pid));
  std::FILE* f = std::fopen(path, "r");
  if (!f) return 0.0;
  unsigned long long size = 0, resident = 0;
  const int got = std::fscanf(f, "%llu %llu", &size, &resident);
  std::fclose(f);
  if (got != 2) return 0.0;
  return double(resident) * double(::sysconf(_SC_PAGESIZE)) / (1024.0 * 1024.0);
}

}  // namespace

ChildSet::ChildSet() {
  const sigset_t s = chld_set();
  pthread_sigmask(SIG_BLOCK, &s, &old_mask_);
}

ChildSet::~ChildSet() {
  for (const Child& c : children_) ::kill(c.pid, SIGKILL);
  for (const Child& c : children_) ::waitpid(c.pid, nullptr, 0);
  pthread_sigmask(SIG_SETMASK, &old_mask_, nullptr);
}

void ChildSet::spawn(int id, const std::vector<std::string>& argv, const std::string& log_path,
                     double kill_after_seconds, double max_rss_mb) {
  std::vector<char*> args;
  for (const std::string& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  const Clock::time_point now = Clock::now();
  const pid_t pid = ::fork();
  if (pid < 0) throw Error(Code::InternalError, std::string("bench: fork failed: ") + std::strerror(errno));
  if (pid == 0) {  // child: only async-signal-safe calls from here to exec
    pthread_sigmask(SIG_SETMASK, &old_mask_, nullptr);
    const int in = ::open("/dev/null", O_RDONLY);
    const int out = ::open(log_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (in >= 0) ::dup2(in, 0);
    if (out >= 0) ::dup2(out, 1), ::dup2(out, 2);
    ::execv(args[0], args.data());
    _exit(127);
  }
  children_.push_back({pid, id, now, now, false, false, max_rss_mb, false});
  if (kill_after_seconds > 0.0) {
    children_.back().has_deadline = true;
    children_.back().deadline =
        now + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(kill_after_seconds));
  }
}

std::vector<ChildExit> ChildSet::wait(std::chrono::milliseconds max_wait) {
  std::vector<ChildExit> done;
  auto reap = [&] {
    for (;;) {
      int status = 0;
      struct rusage ru {};
      const pid_t pid = ::wait4(-1, &status, WNOHANG, &ru);
      if (pid <= 0) return;
      auto it = std::find_if(children_.begin(), children_.end(), [&](const Child& c) { return c.pid == pid; });
      if (it == children_.end()) continue;
      ChildExit e;
      e.id = it->id;
      e.wall_ms = std::chrono::duration<double, std::milli>(Clock::now() - it->started).count();
      e.peak_rss_mb = static_cast<double>(ru.ru_maxrss) / 1024.0;  // ru_maxrss is in KiB
      e.over_memory = it->over_memory;
      e.timed_out = it->killed && !it->over_memory;
      if (WIFEXITED(status)) e.exit_code = WEXITSTATUS(status);
      if (WIFSIGNALED(status)) e.signal = WTERMSIG(status);
      children_.erase(it);
      done.push_back(e);
    }
  };
  reap();
  if (!done.empty() || children_.empty()) return done;
  const Clock::time_point now = Clock::now();
  Clock::time_point wake = now + max_wait;
  for (Child& c : children_) {
    if (c.max_rss_mb > 0.0 && !c.killed) {
      wake = std::min(wake, now + std::chrono::milliseconds(100));
      if (resident_mb(c.pid) > c.max_rss_mb) {
        ::kill(c.pid, SIGKILL);
        c.killed = c.over_memory = true;
        continue;
      }
    }
    if (!c.has_deadline || c.killed) continue;
    if (c.deadline <= now) {
      ::kill(c.pid, SIGKILL);
      c.killed = true;
    } else {
      wake = std::min(wake, c.deadline);
    }
  }
  const auto ns = std::chrono::duration_cast<std::chrono::nanoseconds>(std::max(wake - now, Clock::duration(0)));
  struct timespec ts {
    static_cast<time_t>(ns.count() / 1000000000), static_cast<long>(ns.count() % 1000000000)
  };
  const sigset_t s = chld_set();
  ::sigtimedwait(&s, nullptr, &ts);  // SIGCHLD, a timeout, or EINTR from SIGINT
  reap();
  return done;
}

void ChildSet::kill_all_after(double seconds) {
  const Clock::time_point at =
      Clock::now() + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(seconds));
  for (Child& c : children_) {
    c.deadline = c.has_deadline ? std::min(c.deadline, at) : at;
    c.has_deadline = true;
  }
}

void ChildSet::signal_all(int sig) {
  for (const Child& c : children_) ::kill(c.pid, sig);
}

}  // namespace taut::cli
