// taut report: a sweep's results CSV as Markdown tables shaped like the
// paper's Tables 1-5, plus plots drawn by apps/report/plots.py (matplotlib).
#include <sys/wait.h>
#include <unistd.h>

#include <fcntl.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>

#include "commands.hpp"
#include "config_locator.hpp"
#include "plugin_path_option.hpp"
#include "report_tables.hpp"
#include "results_csv.hpp"
#include "taut/core/status.hpp"
#include "taut/io/plan_file.hpp"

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

// Runs python3 on the plot script; returns the image files it wrote (their
// names relative to `out`), or nothing with a warning on stderr.
std::vector<std::string> draw_plots(const std::string& medians, const std::string& out) {
  const std::string script = locate_shipped("apps/report/plots.py");
  if (!fs::exists(script)) {
    std::cerr << "taut: report: " << script << " not found, no plots drawn\n";
    return {};
  }
  const std::string listing = (fs::path(out) / ".plots.txt").string();
  // Debian's interpreter is the one apt's python3-matplotlib serves; TAUT_PYTHON overrides.
  const char* env = std::getenv("TAUT_PYTHON");
  const std::string python = env && *env ? env : ::access("/usr/bin/python3", X_OK) == 0 ? "/usr/bin/python3" : "python3";
  const pid_t pid = ::fork();
  if (pid == 0) {
    const int fd = ::open(listing.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (fd >= 0) ::dup2(fd, 1);
    ::execlp(python.c_str(), python.c_str(), script.c_str(), medians.c_str(), out.c_str(), static_cast<char*>(nullptr));
    _exit(127);
  }
  int status = 0;
  if (pid < 0 || ::waitpid(pid, &status, 0) < 0 || !WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    std::cerr << "taut: report: " << script
              << " failed (python3 with matplotlib is needed: apt-get install python3-matplotlib), no plots drawn\n";
    return {};
  }
  std::vector<std::string> files;
  std::ifstream in(listing);
  for (std::string line; std::getline(in, line);)
    if (fs::path(line).extension() == ".svg") files.push_back(fs::path(line).filename().string());
  std::error_code ec;
  fs::remove(listing, ec);
  return files;
}

int run_report(ReportOptions o) {
  std::vector<ResultRow> rows;
  std::size_t duplicates = 0;
  rows = merge_results(o.inputs, duplicates);
  if (rows.empty())
    return report_error(static_cast<int>(Code::InputError), o.inputs.front() + ": no result rows");
  if (!o.smooth.empty()) o.roles.smooth = {o.smooth};
  fs::create_directories(o.out);
  const ReportData data(std::move(rows));
  const std::string medians = (fs::path(o.out) / "medians.csv").string();
  write_file_atomically(medians, medians_csv(data));
  const std::vector<std::string> plots = o.no_plots ? std::vector<std::string>{} : draw_plots(medians, o.out);
  std::string source;
  for (const std::string& in : o.inputs) source += (source.empty() ? "" : ", ") + fs::path(in).filename().string();
  const std::string md = (fs::path(o.out) / "README.md").string();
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
