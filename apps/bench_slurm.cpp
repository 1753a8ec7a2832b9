#include "bench_slurm.hpp"

#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <set>

#include "results_csv.hpp"
#include "sbatch.hpp"
#include "slurm_job.hpp"
#include "taut/core/status.hpp"
#include "taut/io/atomic_write.hpp"

namespace taut::cli {

namespace fs = std::filesystem;

namespace {

// The default array size: one task per run, up to this many tasks.
constexpr int kDefaultArray = 100;

std::string number(double v) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

template <class T>
std::string joined(const std::vector<T>& values) {
  std::string out;
  for (const T& v : values) {
    if (!out.empty()) out += ',';
    out += std::to_string(v);
  }
  return out;
}

// What every array task runs: the command as given, less the Slurm flags,
// --jobs (the task's CPUs say it), --shard and --out (the task's own).
std::vector<std::string> run_arguments(const BenchOptions& o) {
  std::vector<std::string> a{"bench"};
  if (!o.sweep_file.empty()) a.push_back(o.sweep_file);
  const auto add = [&a](const char* flag, const std::string& v) {
    if (!v.empty()) a.insert(a.end(), {flag, v});
  };
  add("--data", o.data);
  add("--map", o.map);
  for (const std::string& s : o.scens) add("--scen", s);
  add("--agents", joined(o.agents));
  for (const std::string& c : o.configs) add("--config", c);
  add("--seeds", joined(o.seeds));
  if (o.time_limit) add("--time-limit", number(*o.time_limit));
  if (o.kill_after) add("--kill-after", number(*o.kill_after));
  add("--mem", o.mem);
  add("--plans", o.plans_dir);
  for (const std::string& p : o.plugin_paths) add("--plugin-path", p);
  return a;
}

// #SBATCH lines are split at blanks and read '%' as a pattern.
std::string sbatch_path_problem(const std::string& what, const std::string& path) {
  if (path.find_first_of(" \t\n\r'\"\\%") == std::string::npos) return {};
  return "--slurm: " + what + " '" + path + "' holds a blank, quote, backslash or %, which #SBATCH lines cannot carry";
}

std::string job_name(const BenchOptions& o) {
  std::string name = o.sweep_file.empty() ? "sweep" : fs::path(o.sweep_file).stem().string();
  for (char& c : name)
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '-' && c != '_' && c != '.') c = '_';
  return name.empty() ? "sweep" : name;
}

// How many of each shard's runs its CSV already holds.
std::vector<int> incomplete_shards(const SlurmJob& job, const std::vector<Run>& runs, std::size_t& done) {
  std::vector<int> todo;
  done = 0;
  for (int k = 0; k < job.array; ++k) {
    const std::vector<Run> mine = select_shard(runs, {k, job.array});
    std::set<RunKey> have;
    const std::string csv = shard_csv(job, k);
    if (fs::exists(csv))
      for (const ResultRow& r : read_results(csv)) have.insert(r.key());
    std::size_t present = 0;
    for (const Run& r : mine) present += have.count(r.key);
    done += present;
    if (present < mine.size()) todo.push_back(k);
  }
  return todo;
}

int merge_complete(const SlurmJob& job, std::size_t runs) {
  std::vector<std::string> shards;
  for (int k = 0; k < job.array; ++k) shards.push_back(shard_csv(job, k));
  std::size_t dups = 0;
  write_results(job.out, merge_results(shards, dups));
  std::cerr << "bench: all " << runs << " runs are in the " << job.array << " shard(s) of " << job.shard_dir
            << "; merged into " << job.out << " (nothing to submit)\n";
  return 0;
}

}  // namespace

std::string slurm_usage_problem(const BenchOptions& o) {
  if (!o.slurm) {
    if (o.submit) return "--submit needs --slurm";
    if (o.array) return "--array needs --slurm";
    if (!o.partition.empty()) return "--partition needs --slurm";
    if (!o.slurm_time.empty()) return "--time needs --slurm (per-run limits: --time-limit)";
    return {};
  }
  if (!o.merge.empty()) return "--slurm makes its own merge job: give the sweep, not --merge";
  if (!o.shard.empty()) return "--slurm gives every array task its own --shard: drop --shard";
  if (o.dry_run) return "--slurm writes scripts and runs nothing: drop --dry-run";
  if (o.out.empty()) return "--slurm needs --out results.csv";
  if (o.array && *o.array < 1) return "--array " + std::to_string(*o.array) + ": expected at least 1 task";
  if (!o.partition.empty() &&
      o.partition.find_first_not_of("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789_.,-") !=
          std::string::npos)
    return "--partition '" + o.partition + "': expected a partition name (letters, digits, _ . , -)";
  if (!o.slurm_time.empty()) (void)parse_slurm_time(o.slurm_time);
  return {};
}

int run_slurm(const BenchOptions& o, const Sweep& sweep, const std::vector<Run>& runs, const std::string& exe) {
  if (o.array && static_cast<std::size_t>(*o.array) > runs.size())
    throw Error(Code::UsageError, "bench: --array " + std::to_string(*o.array) + ": the sweep has only " +
                                      std::to_string(runs.size()) + " run(s)");
  SlurmJob job;
  job.name = job_name(o);
  job.workdir = fs::current_path().string();
  job.taut = exe;
  job.out = fs::absolute(o.out).lexically_normal().string();
  job.shard_dir = job.out + ".shards";
  for (const auto& [what, path] : {std::pair<std::string, std::string>{"the current folder", job.workdir},
                                   {"--out", job.out}})
    if (const std::string why = sbatch_path_problem(what, path); !why.empty())
      throw Error(Code::UsageError, "bench: " + why);
  job.run_args = run_arguments(o);
  job.runs = runs.size();
  job.array = o.array.value_or(static_cast<int>(std::min<std::size_t>(runs.size(), kDefaultArray)));
  job.cpus = sweep.jobs.value_or(1);
  const std::size_t per_task = (runs.size() + std::size_t(job.array) - 1) / std::size_t(job.array);
  const double limit = sweep.time_limit.value_or(60.0);
  job.time = !o.slurm_time.empty() ? o.slurm_time
                                   : slurm_time(task_seconds(per_task, job.cpus, o.kill_after.value_or(2.0 * limit + 10.0)));
  if (!o.mem.empty()) job.run_mem_mb = parse_memory_mb(o.mem);
  job.partition = o.partition;

  std::error_code ec;
  fs::create_directories(job.shard_dir, ec);
  if (ec) throw Error(Code::InputError, job.shard_dir + ": cannot make the folder: " + ec.message());
  const std::string array_file = job.shard_dir + "/array.sbatch", merge_file = job.shard_dir + "/merge.sbatch";
  write_files_atomically({{array_file, array_script(job)}, {merge_file, merge_script(job)}});

  std::size_t done = 0;
  const std::vector<int> todo = incomplete_shards(job, runs, done);
  if (todo.empty()) return merge_complete(job, runs.size());
  const std::string tasks = index_list(todo);
  std::cerr << "bench: " << runs.size() << " runs in " << job.array << " array task(s) of up to " << per_task
            << ", " << job.cpus << " at a time, --time=" << job.time;
  if (done > 0) std::cerr << "; " << done << " already done, task(s) " << tasks << " to run";
  std::cerr << "; scripts in " << job.shard_dir << '\n';
  const std::string array_flag = "--array=" + tasks;
  if (!o.submit) {
    std::cout << "jobid=$(sbatch --parsable " << array_flag << ' ' << shell_quote(array_file)
              << ") && sbatch --dependency=afterany:${jobid%%;*} " << shell_quote(merge_file) << '\n';
    return 0;
  }
  const std::string log = job.shard_dir + "/.sbatch." + std::to_string(::getpid()) + ".log";
  const std::string array_id = sbatch({array_flag}, array_file, log);
  const std::string merge_id = sbatch({"--dependency=afterany:" + array_id}, merge_file, log);
  std::cout << array_id << ' ' << merge_id << '\n';
  std::cerr << "bench: submitted job array " << array_id << " (tasks " << tasks << ") and merge job " << merge_id
            << " (after it) -> " << job.out << "; logs in " << job.shard_dir << "; the same command resumes\n";
  return 0;
}

}  // namespace taut::cli
