#pragma once
// The command line of `taut bench`, as parsed.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace taut::cli {

struct BenchOptions {
  std::string sweep_file, map, out, shard, plans_dir, data;
  std::vector<std::string> scens, configs, merge, plugin_paths;
  std::vector<int> agents;
  std::vector<std::uint64_t> seeds;
  std::optional<int> jobs;
  std::optional<double> time_limit, kill_after;
  bool dry_run = false;
  // --slurm and its flags (apps/bench_slurm.hpp).
  bool slurm = false, submit = false;
  std::optional<int> array;
  std::string partition, slurm_time, mem;
};

}  // namespace taut::cli
