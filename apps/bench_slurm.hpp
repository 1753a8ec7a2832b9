#pragma once
// `taut bench SWEEP --slurm`: writes the sweep's job array and merge job
// (apps/slurm_job.hpp) under OUT.shards/ and, with --submit, submits them;
// else prints the sbatch commands. Given again, it submits only the array
// tasks whose shard CSV still lacks runs (their finished rows are kept and
// skipped), and when every shard is complete it merges them into OUT itself.
#include <string>
#include <vector>

#include "bench_options.hpp"
#include "sweep.hpp"

namespace taut::cli {

// "" if the --slurm flags are consistent, else what is wrong (a usage error).
std::string slurm_usage_problem(const BenchOptions& o);

// `runs` is the whole sweep; `exe` the taut executable. Returns the exit code.
int run_slurm(const BenchOptions& o, const Sweep& sweep, const std::vector<Run>& runs, const std::string& exe);

}  // namespace taut::cli
