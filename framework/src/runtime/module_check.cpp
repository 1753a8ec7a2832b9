#include "taut/runtime/module_check.hpp"

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <iostream>
#include <map>
#include <sstream>
#include <string_view>

#include "module_loader.hpp"

namespace taut {

namespace {

using Fields = std::map<std::string, std::string>;

// "k=v k=v ..." -> fields; empty if any token is not k=v.
Fields parse_fingerprint(const char* text) {
  Fields f;
  std::istringstream in(text ? text : "");
  std::string token;
  while (in >> token) {
    const auto eq = token.find('=');
    if (eq == std::string::npos || eq == 0) return {};
    f[token.substr(0, eq)] = token.substr(eq + 1);
  }
  return f;
}

struct Field {
  const char* key;
  const char* meaning;
};
// Fields that change the binary interface when they differ.
constexpr Field kBreaking[] = {
    {"taut", "framework version (0.x: each minor release may change the plugin ABI)"},
    {"stdlib", "C++ standard library (std::string and containers differ between them)"},
    {"cxx11abi", "libstdc++ dual ABI (_GLIBCXX_USE_CXX11_ABI changes std::string and std::list)"},
    {"debug", "libstdc++ debug containers (_GLIBCXX_DEBUG changes container layouts)"},
    {"spdlog", "spdlog version (plugins log through the host's spdlog::logger)"},
    {"eigen", "Eigen version (Eigen types such as taut::Vec2 cross the plugin interface)"},
};
// Fields reported but allowed to differ.
constexpr Field kHarmless[] = {
    {"compiler", "GCC and Clang share the Itanium C++ ABI"},
    {"std", "libstdc++ keeps one ABI across -std levels"},
};

constexpr std::string_view kControl{
    "\x01\x02\x03\x04\x05\x06\x07\x08\x09\x0a\x0b\x0c\x0d\x0e\x0f\x10\x11\x12\x13\x14\x15\x16"
    "\x17\x18\x19\x1a\x1b\x1c\x1d\x1e\x1f\x7f"};

constexpr int kChildSeconds = 60;

// What the child says: "" when the module loaded and made an instance, else why not.
void child_check(const std::filesystem::path& file, const detail::ModuleFile& expected, int out) {
  std::string said;
  const detail::OpenedModule opened = detail::open_module(file, expected);
  if (!opened.descriptor) {
    said = opened.error;
  } else {
    try {
      Plugin* p = opened.descriptor->create();
      if (!p) said = "its create() returned no instance";
      delete p;
    } catch (const std::exception& e) {
      said = std::string("its create() threw: ") + e.what();
    } catch (...) {
      said = "its create() threw";
    }
  }
  said = "done:" + said + '\0';  // the NUL ends the message, whoever else holds the pipe
  for (std::size_t sent = 0; sent < said.size();) {
    const ssize_t n = ::write(out, said.data() + sent, said.size() - sent);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) break;
    sent += static_cast<std::size_t>(n);
  }
}

std::string read_child(int in, pid_t child) {
  std::string got;
  char buf[4096];
  for (int waited_ms = 0;;) {
    pollfd p{in, POLLIN, 0};
    const int ready = ::poll(&p, 1, 1000);
    if (ready < 0 && errno == EINTR) continue;
    if (ready == 0) {
      if ((waited_ms += 1000) >= kChildSeconds * 1000) {
        ::kill(child, SIGKILL);
        return "timeout";
      }
      continue;
    }
    const ssize_t n = ::read(in, buf, sizeof buf);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return got;
    got.append(buf, static_cast<std::size_t>(n));
    if (const auto end = got.find('\0'); end != std::string::npos) return got.substr(0, end);
  }
}

// Loads the module in a child process, so that its constructors (and create())
// cannot crash, end or change this one; "" when it loads.
std::string load_in_child(const std::filesystem::path& file, const detail::ModuleFile& expected) {
  int fds[2];
  if (::pipe2(fds, O_CLOEXEC) != 0) return std::string("cannot be checked: pipe: ") + std::strerror(errno);
  std::cout.flush();
  std::cerr.flush();
  std::fflush(nullptr);
  const pid_t child = ::fork();
  if (child < 0) {
    ::close(fds[0]);
    ::close(fds[1]);
    return std::string("cannot be checked: fork: ") + std::strerror(errno);
  }
  if (child == 0) {
    ::close(fds[0]);
    child_check(file, expected, fds[1]);
    ::_exit(0);
  }
  ::close(fds[1]);
  const std::string said = read_child(fds[0], child);
  ::close(fds[0]);
  int status = 0;
  while (::waitpid(child, &status, 0) < 0 && errno == EINTR) {
  }
  if (said == "timeout")
    return "loading it did not finish within " + std::to_string(kChildSeconds) + " s";
  if (said.rfind("done:", 0) == 0 && WIFEXITED(status) && WEXITSTATUS(status) == 0) return said.substr(5);
  if (WIFSIGNALED(status))
    return "loading it killed the process with signal " + std::to_string(WTERMSIG(status)) + " (" +
           strsignal(WTERMSIG(status)) + ")";
  return "loading it ended the process with exit status " + std::to_string(WEXITSTATUS(status)) +
         " (its initialisation or create() called exit)";
}

}  // namespace

FingerprintCheck check_descriptor(const PluginDescriptor& d) {
  FingerprintCheck c;
  if (d.abi_version != kPluginAbiVersion) {
    c.refusal = "built for plugin ABI " + std::to_string(d.abi_version) + ", this taut has ABI " +
                std::to_string(kPluginAbiVersion) + "; rebuild it against this taut's headers";
    return c;
  }
  const std::string theirs = d.fingerprint ? d.fingerprint : "";
  const Fields mine = parse_fingerprint(TAUT_BUILD_FINGERPRINT), them = parse_fingerprint(d.fingerprint);
  if (them.empty()) {
    c.refusal = "fingerprint '" + theirs + "' is not in this taut's format ('" TAUT_BUILD_FINGERPRINT
                "'); rebuild it against this taut's headers";
    return c;
  }
  auto value = [](const Fields& f, const char* k) {
    auto it = f.find(k);
    return it == f.end() ? std::string("(none)") : it->second;
  };
  for (const Field& f : kBreaking)
    if (value(mine, f.key) != value(them, f.key)) {
      c.refusal = std::string("built with ") + f.key + "=" + value(them, f.key) + ", this taut has " + f.key +
                  "=" + value(mine, f.key) + ": the " + f.meaning + " must match (plugin '" + theirs + "')";
      return c;
    }
  for (const Field& f : kHarmless)
    if (value(mine, f.key) != value(them, f.key))
      c.notes.push_back(std::string(f.key) + " " + value(them, f.key) + " differs from this taut's " +
                        value(mine, f.key) + ", which is fine: " + f.meaning);
  if (d.kind < static_cast<int>(PluginKind::Graph) || d.kind > kLastPluginKind)
    c.refusal = "unknown plugin kind " + std::to_string(d.kind);
  else if (!d.type_name || !*d.type_name)
    c.refusal = "descriptor has no type name";
  else if (std::string_view(d.type_name).find_first_of(kControl) != std::string_view::npos)
    c.refusal = "its type name contains control characters";
  else if (!d.create)
    c.refusal = "descriptor has no create function";
  return c;
}

ModuleCheck check_module(const std::filesystem::path& file) {
  ModuleCheck m;
  m.file = file.string();
  const detail::ModuleFile read = detail::read_module_file(file);
  if (!read.error.empty()) {
    m.load_error = read.error;
    return m;
  }
  m.descriptor_read = true;
  m.abi_version = read.abi_version;
  const PluginDescriptor d = read.view();
  m.verdict = check_descriptor(d);
  if (!read.abi_matches()) return m;
  m.fingerprint = read.fingerprint;
  m.type = read.type;
  m.summary = read.summary;
  m.kind = read.kind;
  if (m.verdict.refusal.empty()) m.load_error = load_in_child(file, read);
  return m;
}

}  // namespace taut
