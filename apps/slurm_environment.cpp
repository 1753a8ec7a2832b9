#include "slurm_environment.hpp"

#include <algorithm>
#include <cstdlib>
#include <string>

#include "taut/core/status.hpp"

namespace taut::cli {

namespace {

// The variable's value as a non-negative integer; nullopt when unset.
std::optional<long long> number(const char* name, const char* what) {
  const char* v = std::getenv(name);
  if (!v) return std::nullopt;
  char* end = nullptr;
  const long long n = std::strtoll(v, &end, 10);
  if (!*v || *end != '\0' || n < 0 || n > 1'000'000'000)
    throw Error(Code::UsageError, std::string(what) + ": " + name + "='" + v + "' is not a non-negative integer");
  return n;
}

long long required(const char* name) {
  const std::optional<long long> n = number(name, "bench: --shard auto");
  if (!n)
    throw Error(Code::UsageError, std::string("bench: --shard auto: ") + name +
                                      " is not set (not a Slurm job array task); give --shard K/N");
  return *n;
}

}  // namespace

Shard shard_from_slurm_environment() {
  const long long id = required("SLURM_ARRAY_TASK_ID");
  const long long count = required("SLURM_ARRAY_TASK_COUNT");
  const long long min = required("SLURM_ARRAY_TASK_MIN");
  const long long step = number("SLURM_ARRAY_TASK_STEP", "bench: --shard auto").value_or(1);
  const std::string where = "bench: --shard auto: task " + std::to_string(id) + " of an array of " +
                            std::to_string(count) + " from " + std::to_string(min) + " step " +
                            std::to_string(step);
  if (count < 1 || step < 1 || id < min || (id - min) % step != 0 || (id - min) / step >= count)
    throw Error(Code::UsageError, where + " is not one of K/N (an array given as a list?); give --shard K/N");
  if (const std::optional<long long> max = number("SLURM_ARRAY_TASK_MAX", "bench: --shard auto");
      max && *max != min + (count - 1) * step)
    throw Error(Code::UsageError, where + " does not end at SLURM_ARRAY_TASK_MAX=" + std::to_string(*max) +
                                      " (an array given as a list?); give --shard K/N");
  return {static_cast<int>((id - min) / step), static_cast<int>(count)};
}

std::optional<int> jobs_from_slurm_environment() {
  const std::optional<long long> n = number("SLURM_CPUS_PER_TASK", "bench: --jobs");
  if (!n) return std::nullopt;
  if (*n < 1) throw Error(Code::UsageError, "bench: --jobs: SLURM_CPUS_PER_TASK=0 is not a CPU count");
  return static_cast<int>(std::min<long long>(*n, kMaxJobs));
}

}  // namespace taut::cli
