// taut bench: a sweep of `taut plan` runs, each its own child process, a few
// at a time, one CSV row per run; resumable, shardable, mergeable.
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <map>
#include <memory>
#include <sstream>

#include "bench_options.hpp"
#include "bench_slurm.hpp"
#include "child_process.hpp"
#include "path_clash.hpp"
#include "commands.hpp"
#include "config_locator.hpp"
#include "plugin_path_option.hpp"
#include "seed_option.hpp"
#include "interrupt.hpp"
#include "progress.hpp"
#include "results_csv.hpp"
#include "run_row.hpp"
#include "slurm_environment.hpp"
#include "slurm_job.hpp"
#include "sweep.hpp"
#include "taut/core/status.hpp"

namespace taut::cli {

namespace fs = std::filesystem;

namespace {

int usage(const std::string& message) { return report_error(static_cast<int>(Code::UsageError), "bench: " + message); }

// A sweep file's maps and scenarios are found here unless --data names a folder.
std::string bundled_maps_dir() {
  const std::string d = data_dir();
  return d.empty() ? std::string("maps") : (fs::path(d) / "maps").string();
}

std::string seconds_problem(const char* flag, const std::optional<double>& v) {
  if (!v || (*v > 0.0 && *v <= kMaxRunSeconds)) return {};
  std::ostringstream os;
  os << flag << " " << *v << ": expected seconds > 0 and at most " << int(kMaxRunSeconds);
  return os.str();
}

// The command line's own mistakes, as one usage message ("" if none).
std::string usage_problem(const BenchOptions& o) {
  for (const int n : o.agents)
    if (n <= 0) return "--agents " + std::to_string(n) + ": agent counts must be positive";
  if (std::string why = seconds_problem("--time-limit", o.time_limit); !why.empty()) return why;
  if (std::string why = seconds_problem("--kill-after", o.kill_after); !why.empty()) return why;
  if (!o.mem.empty()) (void)parse_memory_mb(o.mem);  // throws a usage error
  if (o.jobs && (*o.jobs < 1 || *o.jobs > kMaxJobs))
    return "--jobs " + std::to_string(*o.jobs) + ": expected 1 to " + std::to_string(kMaxJobs);
  std::error_code ec;
  if (!o.plans_dir.empty() && fs::exists(o.plans_dir, ec) && !fs::is_directory(o.plans_dir, ec))
    return "--plans " + o.plans_dir + ": not a folder";
  return slurm_usage_problem(o);
}

// The folder for --plans, made if need be; Error(InputError) if it cannot be written.
void make_plans_folder(const std::string& dir) {
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) throw Error(Code::InputError, "bench: --plans " + dir + ": cannot make the folder: " + ec.message());
  if (::access(dir.c_str(), W_OK) != 0)
    throw Error(Code::InputError, "bench: --plans " + dir + ": cannot write there: " + std::strerror(errno));
}

Sweep sweep_from(const BenchOptions& o) {
  Sweep s;
  if (!o.sweep_file.empty()) {
    s = read_sweep_file(o.sweep_file, o.data.empty() ? bundled_maps_dir() : o.data);
    if (!o.map.empty() || !o.scens.empty())
      throw Error(Code::UsageError, "bench: give a sweep file or --map/--scen, not both");
  } else {
    if (!o.data.empty()) throw Error(Code::UsageError, "bench: --data applies to a sweep file, not to --map/--scen");
    if (o.map.empty() || o.scens.empty() || o.agents.empty())
      throw Error(Code::UsageError, "bench: give a sweep file, or --map M --scen S --agents N,... (see --help)");
    s.instances.push_back({o.map, o.scens, {}});
    s.configs.push_back(resolve_config("default", ""));
  }
  if (!o.configs.empty()) {
    s.configs.clear();
    for (const std::string& c : o.configs) s.configs.push_back(resolve_config(c, ""));
  }
  if (!o.agents.empty()) {
    s.agents = o.agents;
    for (SweepInstance& i : s.instances) i.agents.clear();
  }
  if (!o.seeds.empty()) s.seeds = o.seeds;
  if (o.time_limit) s.time_limit = o.time_limit;
  if (o.jobs) s.jobs = o.jobs;
  return s;
}

// Every input file must exist before anything runs: a typo costs no sweep.
void check_inputs(const std::vector<Run>& runs) {
  std::map<std::string, const char*> files;
  for (const Run& r : runs) files.emplace(r.map_path, "map"), files.emplace(r.scen_path, "scenario"),
      files.emplace(r.config_path, "config");
  for (const auto& [path, what] : files)
    if (!fs::is_regular_file(path)) throw Error(Code::InputError, path + ": no such " + std::string(what) + " file");
}

std::string self_exe() {
  std::error_code ec;
  const fs::path p = fs::read_symlink("/proc/self/exe", ec);
  if (ec) throw Error(Code::InternalError, "bench: cannot find its own executable: " + ec.message());
  return p.string();
}

std::string make_temp_dir() {
  const char* base = std::getenv("TMPDIR");
  std::string pattern = std::string(base && *base ? base : "/tmp") + "/taut-bench-XXXXXX";
  if (!::mkdtemp(pattern.data())) throw Error(Code::InternalError, "bench: cannot make a temporary folder");
  return pattern;
}

std::string file_name(const RunKey& k) {
  return k.scenario + "_" + std::to_string(k.agents) + "_" + k.config + "_" + std::to_string(k.seed) + ".json";
}

// Moves a run's plan file into the --plans folder (copied across file
// systems); a plan that cannot be kept is said once and the sweep goes on.
void keep_plan(const std::string& plan, const std::string& dir, const RunKey& key) {
  static bool warned = false;
  const fs::path to = fs::path(dir) / file_name(key);
  std::error_code ec;
  fs::rename(plan, to, ec);
  if (ec) fs::copy_file(plan, to, fs::copy_options::overwrite_existing, ec);
  if (ec && !warned) {
    std::cerr << "taut: bench: cannot keep plans in " << dir << " (" << ec.message() << "); the sweep goes on\n";
    warned = true;
  }
}

int run_merge(const BenchOptions& o) {
  if (o.out.empty()) return usage("--merge needs --out all.csv");
  std::size_t dups = 0;
  const std::vector<ResultRow> rows = merge_results(o.merge, dups);
  write_results(o.out, rows);
  std::cerr << "bench: merged " << o.merge.size() << " file(s): " << rows.size() << " rows, " << dups
            << " duplicate(s) dropped -> " << o.out << '\n';
  return 0;
}

int run_bench(const BenchOptions& o) {
  if (const std::string why = usage_problem(o); !why.empty()) return usage(why);
  if (!o.merge.empty()) return run_merge(o);
  const Sweep sweep = sweep_from(o);
  // Inside a Slurm allocation the task's CPUs are the default (over the sweep file's).
  const std::optional<int> allocated = o.jobs ? std::nullopt : jobs_from_slurm_environment();
  const int jobs = allocated.value_or(sweep.jobs.value_or(1));
  std::vector<Run> runs = sweep.runs();
  if (!o.shard.empty())
    runs = select_shard(runs, o.shard == "auto" ? shard_from_slurm_environment() : parse_shard(o.shard));
  check_inputs(runs);
  std::vector<NamedPath> inputs{{"sweep file", o.sweep_file}};
  for (const Run& r : runs)
    inputs.insert(inputs.end(), {{"map", r.map_path}, {"scenario", r.scen_path}, {"config", r.config_path}});
  refuse_path_clashes("bench", {{"--out", o.out}}, inputs);
  if (o.slurm) return run_slurm(o, sweep, runs, self_exe());
  if (o.dry_run) {
    for (const Run& r : runs) std::cout << r.key.describe() << '\n';
    return 0;
  }
  if (o.out.empty()) return usage("--out results.csv is required");
  if (!o.plans_dir.empty()) make_plans_folder(o.plans_dir);
  ResultsFile results(o.out);
  std::vector<Run> todo;
  for (const Run& r : runs)
    if (!results.has(r.key)) todo.push_back(r);
  if (todo.size() < runs.size())
    std::cerr << "bench: " << runs.size() - todo.size() << " of " << runs.size() << " runs already in " << o.out
              << ", skipped\n";

  if (allocated)
    std::cerr << "bench: " << jobs << " run(s) at a time (SLURM_CPUS_PER_TASK; --jobs overrides)\n";
  const double limit = sweep.time_limit.value_or(60.0);
  const double kill_after = o.kill_after.value_or(2.0 * limit + 10.0);
  const double max_rss_mb = o.mem.empty() ? 0.0 : double(parse_memory_mb(o.mem));
  const std::string exe = self_exe();
  const std::string tmp = make_temp_dir();
  const std::atomic<bool>* cancel = interrupt_flag();
  Progress progress("bench", todo.size());
  std::size_t next = 0, failed = 0, written = 0;
  bool cancelled = false;
  {
    ChildSet children;
    while (true) {
      if (!cancelled && cancel->load()) {
        cancelled = true;
        children.signal_all(SIGTERM);  // each stops at its next deadline check and exits 21
        children.kill_all_after(5.0);  // or is killed
      }
      while (!cancelled && next < todo.size() && children.running() < static_cast<std::size_t>(jobs)) {
        const Run& r = todo[next];
        const std::string base = tmp + "/" + std::to_string(next);
        std::vector<std::string> argv{exe, "plan", "--map", r.map_path, "--scen", r.scen_path, "--agents",
                                      std::to_string(r.key.agents), "--config", r.config_path, "--seed",
                                      std::to_string(r.key.seed), "--keep-invalid", "--quiet", "--out",
                                      base + ".json"};
        if (sweep.time_limit) argv.insert(argv.end(), {"--time-limit", std::to_string(*sweep.time_limit)});
        for (const std::string& a : plugin_path_arguments(o.plugin_paths)) argv.push_back(a);
        children.spawn(static_cast<int>(next), argv, base + ".log", kill_after, max_rss_mb);
        ++next;
      }
      if (children.running() == 0) break;
      for (const ChildExit& e : children.wait(std::chrono::milliseconds(250))) {
        const Run& r = todo[static_cast<std::size_t>(e.id)];
        const std::string base = tmp + "/" + std::to_string(e.id);
        const ResultRow row = make_row(r, e, base + ".json", base + ".log");
        const std::string& status = row.get("status");
        // A run stopped by Ctrl-C is not a result: the next sweep redoes it.
        const bool stopped = cancelled && (status == "cancelled" || status == "crashed" || status == "timeout");
        if (!stopped) {
          results.append(row);
          ++written;
          const bool bad = status == "timeout" || status == "crashed" || status == "error";
          failed += bad;
          progress.finished(bad, r.key.describe() + ": " + status + " " + row.get("wall_ms") + " ms" +
                                     (row.get("message").empty() ? "" : " (" + row.get("message") + ")"));
          if (!o.plans_dir.empty() && fs::exists(base + ".json")) keep_plan(base + ".json", o.plans_dir, r.key);
        }
        std::error_code ec;
        fs::remove(base + ".json", ec);
        fs::remove(base + ".log", ec);
      }
      progress.tick();
    }
  }
  progress.done();
  std::error_code ec;
  fs::remove_all(tmp, ec);
  std::cerr << "bench: " << written << " run(s) written to " << o.out << ", " << failed
            << " failed (timeout, crash or error)";
  if (cancelled) std::cerr << "; cancelled with " << todo.size() - written << " run(s) left (run the same command to resume)";
  std::cerr << '\n';
  if (cancelled) return static_cast<int>(Code::Cancelled);
  // Nothing came of the sweep: no run ended other than by time-out, crash or error.
  if (written > 0 && failed == written)
    return report_error(static_cast<int>(Code::NoSolution),
                        "bench: every run failed (" + std::to_string(failed) + " of " + std::to_string(written) +
                            "); see the message column of " + o.out);
  return 0;
}

}  // namespace

void add_bench_command(CLI::App& app, int& exit_code) {
  auto o = std::make_shared<BenchOptions>();
  CLI::App* cmd = app.add_subcommand(
      "bench", "Run a sweep of taut plan runs (maps x scenarios x agents x configs x seeds) into a CSV");
  cmd->add_option("sweep", o->sweep_file, "sweep TOML file (see configs/bench/); or use --map/--scen/--agents");
  cmd->add_option("--data", o->data,
                  "folder the sweep file's map and scenario paths are relative to (default: the bundled maps/)");
  cmd->add_option("--map", o->map, "MovingAI .map or ROS map_server .yaml file");
  cmd->add_option("--scen", o->scens, "MovingAI .scen file(s) for --map")->delimiter(',');
  cmd->add_option("--agents", o->agents, "agent counts, e.g. 10,20,50")->delimiter(',');
  cmd->add_option("--config", o->configs, "pipeline(s): a bundled name (default, raw, ...) or a .toml path")
      ->delimiter(',');
  cmd->add_option("--seeds", o->seeds, "seeds, e.g. 0,1,2 (default 0)")->delimiter(',')->check(non_negative_integer());
  cmd->add_option("--jobs,-j", o->jobs,
                  "runs at a time (default: SLURM_CPUS_PER_TASK inside a Slurm job, else the sweep file's, else 1)");
  cmd->add_option("--time-limit", o->time_limit, "seconds per run (default: each config's own)");
  cmd->add_option("--kill-after", o->kill_after,
                  "kill a run after this many seconds (default: 2 x time limit + 10; the row says timeout)");
  cmd->add_option("--mem", o->mem,
                  "memory per run (500M, 4G): a run whose resident memory passes it is killed (its row says "
                  "out_of_memory); with --slurm a task asks for --jobs x it x 1.1 + 256M");
  cmd->add_option("--out,-o", o->out, "results CSV: created, or resumed (its runs are skipped)");
  cmd->add_option("--shard", o->shard,
                  "K/N: only every N-th run starting at run K (0 <= K < N); auto: K/N of this Slurm array task");
  cmd->add_option("--plans", o->plans_dir, "keep every run's plan file in this folder");
  cmd->add_option("--merge", o->merge, "join results CSVs into --out, dropping duplicate runs")->expected(1, -1);
  add_plugin_path_option(cmd, o->plugin_paths, "extra plugin folder for every run (repeatable)");
  cmd->add_flag("--dry-run", o->dry_run, "list the runs (after --shard) and exit");
  cmd->add_flag("--slurm", o->slurm,
                "write OUT.shards/array.sbatch (a job array: task K runs --shard K/N into its own CSV) and "
                "merge.sbatch (merges them into OUT), and print the sbatch commands; given again: only the "
                "unfinished tasks (their finished rows are kept), or, all done, the merge");
  cmd->add_option("--array", o->array, "with --slurm: N array tasks (default: one per run, at most 100)");
  cmd->add_option("--partition", o->partition, "with --slurm: the Slurm partition (default: the cluster's)");
  cmd->add_option("--time", o->slurm_time,
                  "with --slurm: HH:MM:SS or D-HH:MM:SS per array task (default: its runs' kill deadlines "
                  "x 1.25 + 5 min)");
  cmd->add_flag("--submit", o->submit,
                "with --slurm: submit with sbatch (array, then merge with --dependency=afterany) and print the "
                "two job ids; sbatch missing or failing exits 33");
  cmd->callback([o, &exit_code] { exit_code = run_bench(*o); });
}

}  // namespace taut::cli
