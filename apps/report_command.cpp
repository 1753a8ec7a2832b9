// taut report: a sweep's results CSV as Markdown tables shaped like the
// paper's Tables 1-5, plus plots drawn by apps/report/plots.py (matplotlib).
// Every file is written whole or not at all; a CSV with a non-finite or
// negative number is refused naming its record (30); --out that is a file is
// a usage error (33), one that cannot be made or written an input error (30);
// without a python3 that has matplotlib the tables are written with a warning.
#include <sys/wait.h>
#include <unistd.h>

#include <fcntl.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <sstream>

#include "commands.hpp"
#include "config_locator.hpp"
#include "plugin_path_option.hpp"
#include "path_clash.hpp"
#include "report_tables.hpp"
#include "results_csv.hpp"
#include "taut/core/status.hpp"
#include "taut/io/atomic_write.hpp"

namespace taut::cli {

namespace fs = std::filesystem;

namespace {

struct ReportOptions {
  std::vector<std::string> inputs;
  std::string out;
  bool no_plots = false;
  ReportRoles roles;
  std::string smooth;
  std::vector<std::string> plugin_paths;  // checked like everywhere; report loads no plugin
};

// The plot script's outcome: the image files it wrote and, on failure, its
// exit code and last line ("error: why").
struct ScriptRun {
  int code = 0;  // exit code, or 128 + signal
  std::vector<std::string> written;
  std::string error;
};

ScriptRun run_script(const std::string& python, const std::string& script, const std::string& medians,
                     const std::string& out) {
  int fds[2];
  if (::pipe2(fds, O_CLOEXEC) != 0)
    throw Error(Code::InternalError, std::string("report: cannot start the plots: ") + std::strerror(errno));
  const pid_t pid = ::fork();
  if (pid == 0) {  // stdout to the pipe; the script's own diagnostics stay out of ours
    const int null = ::open("/dev/null", O_RDWR);
    ::dup2(fds[1], 1);
    if (null >= 0) ::dup2(null, 0), ::dup2(null, 2);
    ::execlp(python.c_str(), python.c_str(), script.c_str(), medians.c_str(), out.c_str(), static_cast<char*>(nullptr));
    _exit(127);
  }
  ::close(fds[1]);
  std::string text;
  char buf[4096];
  for (ssize_t n; (n = ::read(fds[0], buf, sizeof buf)) != 0;) {
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) break;
    text.append(buf, std::size_t(n));
  }
  ::close(fds[0]);
  int status = 0;
  if (pid < 0 || ::waitpid(pid, &status, 0) < 0)
    throw Error(Code::InternalError, std::string("report: cannot run the plots: ") + std::strerror(errno));
  ScriptRun r;
  r.code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  std::istringstream lines(text);
  for (std::string line; std::getline(lines, line);) {
    if (line.rfind("error: ", 0) == 0) r.error = line.substr(7);
    else if (fs::path(line).extension() == ".svg") r.written.push_back(fs::path(line).filename().string());
  }
  return r;
}

// Runs python3 on the plot script; returns the SVG files it wrote (names
// relative to `out`). Without a python3 or matplotlib: a warning, no plots.
// Throws Error when the script fails otherwise (InputError: it could not write).
std::vector<std::string> draw_plots(const std::string& medians, const std::string& out) {
  const std::string script = locate_shipped("apps/report/plots.py");
  if (!fs::exists(script)) {
    std::cerr << "taut: report: " << script << " not found, no plots drawn\n";
    return {};
  }
  // Debian's interpreter is the one apt's python3-matplotlib serves; TAUT_PYTHON overrides.
  const char* env = std::getenv("TAUT_PYTHON");
  const std::string python = env && *env ? env : ::access("/usr/bin/python3", X_OK) == 0 ? "/usr/bin/python3" : "python3";
  const ScriptRun r = run_script(python, script, medians, out);
  switch (r.code) {
    case 0: return r.written;
    case 127:
      std::cerr << "taut: report: cannot run " << python << " (set TAUT_PYTHON to a python3 with matplotlib), "
                << "no plots drawn\n";
      return {};
    case 3:
      std::cerr << "taut: report: " << r.error << ": apt-get install python3-matplotlib, or set TAUT_PYTHON; "
                << "no plots drawn\n";
      return {};
    case 4: throw Error(Code::InputError, "report: " + r.error);
    default:
      // A user's TAUT_PYTHON that is no python3 (or fails before the script
      // runs) is the user's setting, not a bug of the script.
      if (env && *env) {
        std::cerr << "taut: report: TAUT_PYTHON=" << python << " could not run " << script << " (exit " << r.code
                  << (r.error.empty() ? "" : ": " + r.error) << "), no plots drawn\n";
        return {};
      }
      throw Error(Code::InternalError, "report: " + script + " failed (exit " + std::to_string(r.code) + ")" +
                                           (r.error.empty() ? "" : ": " + r.error));
  }
}

// The output folder, made if need be: a file there is a usage error, a
// folder that cannot be made or written an input error.
void make_out_folder(const std::string& out) {
  std::error_code ec;
  if (fs::exists(out, ec) && !fs::is_directory(out, ec))
    throw Error(Code::UsageError, "report: --out " + out + " is a file; give a folder");
  fs::create_directories(out, ec);
  if (ec) throw Error(Code::InputError, "report: --out " + out + ": cannot make the folder: " + ec.message());
  if (::access(out.c_str(), W_OK) != 0)
    throw Error(Code::InputError, "report: --out " + out + ": cannot write there: " + std::strerror(errno));
}

int run_report(ReportOptions o) {
  const std::string medians = (fs::path(o.out) / "medians.csv").string();
  const std::string md = (fs::path(o.out) / "README.md").string();
  std::vector<NamedPath> inputs;
  for (const std::string& in : o.inputs) inputs.push_back({"results", in});
  refuse_path_clashes("report", {{"--out (its medians.csv)", medians}, {"--out (its README.md)", md}}, inputs);
  std::size_t duplicates = 0;
  std::vector<ResultRow> rows = merge_results(o.inputs, duplicates);
  if (rows.empty())
    return report_error(static_cast<int>(Code::InputError), o.inputs.front() + ": no result rows");
  if (!o.smooth.empty()) o.roles.smooth = {o.smooth};
  make_out_folder(o.out);
  const ReportData data(std::move(rows));
  write_file_atomically(medians, medians_csv(data));
  const std::vector<std::string> plots = o.no_plots ? std::vector<std::string>{} : draw_plots(medians, o.out);
  std::string source;
  for (const std::string& in : o.inputs) source += (source.empty() ? "" : ", ") + fs::path(in).filename().string();
  write_file_atomically(md, report_markdown(data, o.roles, source, plots));
  std::cerr << "report: " << md << ", " << medians << (plots.empty() ? "" : ", plots") << '\n';
  return 0;
}

}  // namespace

void add_report_command(CLI::App& app, int& exit_code) {
  auto o = std::make_shared<ReportOptions>();
  CLI::App* cmd = app.add_subcommand("report", "Tables (Markdown) and plots (SVG, PNG) from taut bench results");
  cmd->add_option("results", o->inputs, "results CSV(s) from taut bench")->required()->check(CLI::ExistingFile);
  cmd->add_option("--out,-o", o->out, "folder for README.md, medians.csv and the plots")->required();
  cmd->add_flag("--no-plots", o->no_plots, "tables only");
  cmd->add_option("--full", o->roles.full, "config label of the full pipeline (default: default)");
  cmd->add_option("--raw", o->roles.raw, "config label of PiBT-8 alone (default: raw)");
  cmd->add_option("--smooth", o->smooth, "config label of smoothing without repair (default: smooth_lb or smooth)");
  cmd->add_option("--pibt4", o->roles.pibt4, "config label of the 4-connected pipeline (default: pibt4)");
  cmd->add_option("--naive", o->roles.naive, "config label of naive string pulling (default: naive_pull)");
  add_plugin_path_option(cmd, o->plugin_paths, "extra plugin folder (repeatable; report loads no plugin)");
  cmd->callback([o, &exit_code] { exit_code = run_report(*o); });
}

}  // namespace taut::cli
