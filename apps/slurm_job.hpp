#pragma once
// A sweep as Slurm jobs (`taut bench SWEEP --slurm`): one job array whose
// task K of N runs `taut bench ... --shard K/N` into its own CSV,
// SHARDS/shard-K-of-N.csv, and a merge job, submitted with
// --dependency=afterany on the array, that joins the shards into the results
// CSV with `taut bench --merge`. The scripts are plain sbatch files:
//
//   SHARDS/array.sbatch   #SBATCH --array=0-(N-1), --cpus-per-task, --time, --mem
//   SHARDS/merge.sbatch   merges the shards that wrote a CSV, and says so
//                         when runs are missing
//   SHARDS/task-K.log     each task's output (appended across resubmissions)
//
// Limits: each run is killed by taut after its kill deadline (--kill-after,
// by default 2 x the time limit + 10 s), so a task of R runs, J at a time,
// needs at most ceil(R / J) deadlines; it asks Slurm for that plus a margin.
// A per-run memory of M MB asks for J x M plus a margin, and the runs get
// TAUT_MEMORY_LIMIT_MB=M (inputs needing more are refused).
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

namespace taut::cli {

struct SlurmJob {
  std::string name;                    // for --job-name: taut-bench-NAME, taut-merge-NAME
  std::string workdir;                 // the folder the command was given in (--chdir)
  std::string taut;                    // the taut executable, absolute
  std::string shard_dir;               // absolute
  std::string out;                     // the merged results CSV
  std::vector<std::string> run_args;   // `bench ...` arguments of every task, without --shard/--out
  std::size_t runs = 0;                // in the whole sweep
  int array = 1;                       // N
  int cpus = 1;                        // runs at a time per task
  std::string time;                    // Slurm's [D-]HH:MM:SS, per task
  std::optional<long long> run_mem_mb; // per run
  std::string partition;               // "" = the cluster's default
};

// SHARDS/shard-K-of-N.csv.
std::string shard_csv(const SlurmJob& job, int k);
std::string array_script(const SlurmJob& job);
std::string merge_script(const SlurmJob& job);

// The seconds a task of `runs` runs, `jobs` at a time, each killed after
// `kill_after` s, may take: ceil(runs / jobs) x kill_after x 1.25 + 5 min.
double task_seconds(std::size_t runs, int jobs, double kill_after);
// The memory a task asks for: jobs x run_mb x 1.1 + 256 MB (taut bench itself).
long long task_memory_mb(int jobs, long long run_mb);
// Seconds as Slurm's D-HH:MM:SS (rounded up to a whole minute).
std::string slurm_time(double seconds);
// "[D-]HH:MM:SS" -> seconds; throws Error(UsageError) naming --time.
double parse_slurm_time(const std::string& text);
// "500", "500M", "4G", "1T", "2048K" -> MB (Slurm's units: K, M, G, T of 1024);
// throws Error(UsageError) naming --mem.
long long parse_memory_mb(const std::string& text);
// Array indices as Slurm's --array list: {0,1,2,3} -> "0-3", {1,3,4,5} -> "1,3-5".
std::string index_list(const std::vector<int>& indices);
// 'text' for the shell.
std::string shell_quote(const std::string& text);

}  // namespace taut::cli
