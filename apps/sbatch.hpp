#pragma once
// Submitting a batch script with Slurm's sbatch (found on PATH), for
// `taut bench --slurm --submit`.
#include <string>
#include <vector>

namespace taut::cli {

// Runs `sbatch --parsable ARGS... SCRIPT` and returns the job id it prints
// ("1234" of "1234" or "1234;cluster"). Its output goes through `log_path`
// (removed afterwards). Throws Error(UsageError) with one line when sbatch
// is not on PATH, fails (its last line of output is quoted), or prints no id.
std::string sbatch(const std::vector<std::string>& args, const std::string& script, const std::string& log_path);

}  // namespace taut::cli
