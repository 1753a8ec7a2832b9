#pragma once
// What `taut bench` reads from a Slurm allocation: which shard an array task
// is (`--shard auto`) and how many CPUs it was given (the default --jobs).
//
// A job array's indices need not start at 0 (`--array=1-4`) and may step
// (`--array=0-14:5`): task (SLURM_ARRAY_TASK_ID - SLURM_ARRAY_TASK_MIN) /
// SLURM_ARRAY_TASK_STEP is shard K of SLURM_ARRAY_TASK_COUNT.
#include <optional>

#include "sweep.hpp"

namespace taut::cli {

// Throws Error(UsageError) naming the variable when the task is not in a job
// array, or its variables are not numbers or do not describe one K/N.
Shard shard_from_slurm_environment();

// SLURM_CPUS_PER_TASK, when set (clamped to kMaxJobs); throws
// Error(UsageError) if it is set but not a positive integer.
std::optional<int> jobs_from_slurm_environment();

}  // namespace taut::cli
