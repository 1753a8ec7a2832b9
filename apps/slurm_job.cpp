#include "slurm_job.hpp"

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <sstream>

#include "taut/core/status.hpp"

namespace taut::cli {

namespace {

// The #SBATCH lines both scripts share, after the job's own.
void common_lines(std::ostringstream& s, const SlurmJob& job, const std::string& log) {
  if (!job.partition.empty()) s << "#SBATCH --partition=" << job.partition << '\n';
  s << "#SBATCH --chdir=" << job.workdir << '\n'
    << "#SBATCH --output=" << job.shard_dir << '/' << log << '\n'
    << "#SBATCH --open-mode=append\n";
}

std::string command_line(const std::vector<std::string>& words) {
  std::string out;
  for (const std::string& w : words) {
    if (!out.empty()) out += ' ';
    out += shell_quote(w);
  }
  return out;
}

// The shard CSV of the task whose index the shell variable `var` holds.
std::string shard_csv_of(const SlurmJob& job, const std::string& var) {
  return shell_quote(job.shard_dir + "/shard-") + "\"${" + var + "}\"" +
         shell_quote("-of-" + std::to_string(job.array) + ".csv");
}

[[noreturn]] void bad(const std::string& flag, const std::string& text, const std::string& expected) {
  throw Error(Code::UsageError, "bench: " + flag + " '" + text + "': expected " + expected);
}

}  // namespace

std::string shard_csv(const SlurmJob& job, int k) {
  return job.shard_dir + "/shard-" + std::to_string(k) + "-of-" + std::to_string(job.array) + ".csv";
}

std::string array_script(const SlurmJob& job) {
  std::ostringstream s;
  const std::string n = std::to_string(job.array);
  s << "#!/bin/bash\n"
    << "#SBATCH --job-name=taut-bench-" << job.name << '\n'
    << "#SBATCH --array=0-" << job.array - 1 << '\n'
    << "#SBATCH --ntasks=1\n"
    << "#SBATCH --cpus-per-task=" << job.cpus << '\n'
    << "#SBATCH --time=" << job.time << '\n';
  if (job.run_mem_mb) s << "#SBATCH --mem=" << task_memory_mb(job.cpus, *job.run_mem_mb) << "M\n";
  common_lines(s, job, "task-%a.log");
  s << "# Task K of N = " << n << " runs the sweep's runs K, K + N, K + 2N, ... into its own CSV, " << job.cpus
    << " at a time\n"
    << "# (SLURM_CPUS_PER_TASK). Runs already in that CSV are skipped: resubmitting resumes.\n";
  s << "cd " << shell_quote(job.workdir) << " || exit 30\n";
  if (job.run_mem_mb) s << "export TAUT_MEMORY_LIMIT_MB=" << *job.run_mem_mb << '\n';
  std::vector<std::string> words{job.taut};
  words.insert(words.end(), job.run_args.begin(), job.run_args.end());
  s << "exec " << command_line(words) << " --shard \"${SLURM_ARRAY_TASK_ID}/" << n << "\" --out "
    << shard_csv_of(job, "SLURM_ARRAY_TASK_ID") << '\n';
  return s.str();
}

std::string merge_script(const SlurmJob& job) {
  std::ostringstream s;
  s << "#!/bin/bash\n"
    << "#SBATCH --job-name=taut-merge-" << job.name << '\n'
    << "#SBATCH --ntasks=1\n"
    << "#SBATCH --cpus-per-task=1\n"
    << "#SBATCH --time=00:15:00\n";
  common_lines(s, job, "merge.log");
  s << "# Joins the shards that wrote a CSV into the results; runs a dead task left undone\n"
    << "# are missing until the same `taut bench --slurm` command is given again.\n"
    << "cd " << shell_quote(job.workdir) << " || exit 30\n"
    << "shards=()\n"
    << "for k in $(seq 0 " << job.array - 1 << "); do\n"
    << "  f=" << shard_csv_of(job, "k") << "\n"
    << "  if [ -s \"$f\" ]; then shards+=(\"$f\"); fi\n"
    << "done\n"
    << "if [ ${#shards[@]} -eq 0 ]; then\n"
    << "  echo " << shell_quote("taut: bench: no array task wrote its CSV; see " + job.shard_dir + "/task-*.log")
    << " >&2\n"
    << "  exit 30\n"
    << "fi\n"
    << command_line({job.taut, "bench", "--merge"}) << " \"${shards[@]}\" --out " << shell_quote(job.out)
    << " || exit $?\n"
    << "rows=$(($(wc -l < " << shell_quote(job.out) << ") - 1))\n"
    << "if [ \"$rows\" -lt " << job.runs << " ]; then\n"
    << "  echo \"taut: bench: $rows of " << job.runs << " runs merged; give the same taut bench --slurm command "
    << "again to run the rest\" >&2\n"
    << "fi\n";
  return s.str();
}

double task_seconds(std::size_t runs, int jobs, double kill_after) {
  const double rounds = std::ceil(double(runs) / double(jobs < 1 ? 1 : jobs));
  return rounds * kill_after * 1.25 + 300.0;
}

long long task_memory_mb(int jobs, long long run_mb) {
  return static_cast<long long>(std::ceil(double(jobs) * double(run_mb) * 1.1)) + 256;
}

std::string slurm_time(double seconds) {
  const long long minutes = static_cast<long long>(std::ceil(seconds / 60.0));
  char buf[48];
  std::snprintf(buf, sizeof buf, "%lld-%02lld:%02lld:00", minutes / 1440, minutes / 60 % 24, minutes % 60);
  return buf;
}

double parse_slurm_time(const std::string& text) {
  long long d = 0, h = 0, m = 0, sec = 0;
  int used = 0;
  const bool with_days = text.find('-') != std::string::npos;
  const int got = with_days ? std::sscanf(text.c_str(), "%lld-%lld:%lld:%lld%n", &d, &h, &m, &sec, &used)
                            : std::sscanf(text.c_str(), "%lld:%lld:%lld%n", &h, &m, &sec, &used);
  const bool ok = got == (with_days ? 4 : 3) && used == int(text.size()) && text.front() >= '0' &&
                  text.front() <= '9' && d >= 0 && d <= 365 && h >= 0 && m >= 0 && m < 60 && sec >= 0 &&
                  sec < 60 && (!with_days || h < 24) && h <= 365 * 24;
  if (!ok) bad("--time", text, "HH:MM:SS or D-HH:MM:SS (at most 365 days)");
  const double total = double(((d * 24 + h) * 60 + m) * 60 + sec);
  if (total <= 0) bad("--time", text, "a time > 0");
  return total;
}

long long parse_memory_mb(const std::string& text) {
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  const std::string unit = end ? std::string(end) : std::string();
  double mb = -1;
  if (!text.empty() && text.front() >= '0' && text.front() <= '9') {
    if (unit.empty() || unit == "M" || unit == "m") mb = v;
    else if (unit == "K" || unit == "k") mb = v / 1024.0;
    else if (unit == "G" || unit == "g") mb = v * 1024.0;
    else if (unit == "T" || unit == "t") mb = v * 1024.0 * 1024.0;
  }
  if (!(mb >= 1.0) || mb > double(std::int64_t{1} << 40))
    bad("--mem", text, "memory per run, e.g. 500M, 4G (at least 1M)");
  return static_cast<long long>(std::ceil(mb));
}

std::string index_list(const std::vector<int>& indices) {
  std::string out;
  for (std::size_t i = 0; i < indices.size();) {
    std::size_t j = i;
    while (j + 1 < indices.size() && indices[j + 1] == indices[j] + 1) ++j;
    if (!out.empty()) out += ',';
    out += std::to_string(indices[i]);
    if (j > i) out += '-' + std::to_string(indices[j]);
    i = j + 1;
  }
  return out;
}

std::string shell_quote(const std::string& text) {
  std::string out = "'";
  for (char c : text) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

}  // namespace taut::cli
