#pragma once
// A benchmark sweep: maps x scenarios x agent counts x configs x seeds, each
// combination one `taut plan` run. Read from a TOML sweep file
//
//   [sweep]
//   configs = ["raw", "default"]   # bundled config names, or .toml paths relative to this file
//   agents = [10, 20, 50]
//   seeds = [0]                     # optional, default [0]
//   time_limit = 60.0               # optional: seconds per run, up to 1e6 (else each config's own)
//   jobs = 2                        # optional: runs at a time (1 to 1024)
//
//   [[instances]]                   # one per map; paths relative to the data folder
//   map = "Berlin_1_256.map"
//   scens = ["Berlin_1_256-random-20.scen"]
//   agents = [100, 200]             # optional: this map's own agent counts
//
// or built from command-line flags. Runs are named by their key (map and
// scenario file stems, agents, config stem, seed), which is what a results
// CSV resumes and merges by.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace taut::cli {

struct RunKey {
  std::string map, scenario;  // file stems, e.g. "Berlin_1_256", "Berlin_1_256-random-20"
  int agents = 0;
  std::string config;  // config file stem, e.g. "default"
  std::uint64_t seed = 0;
  auto operator<=>(const RunKey&) const = default;
  std::string describe() const;  // "Berlin_1_256-random-20 100 agents default seed 0"
};

struct Run {
  RunKey key;
  std::string map_path, scen_path, config_path;
};

struct SweepConfig {
  std::string label, path;
};

struct SweepInstance {
  std::string map_path;
  std::vector<std::string> scen_paths;
  std::vector<int> agents;  // empty: the sweep's
};

// The longest time a run may be given (time_limit, --time-limit, --kill-after):
// 1,000,000 s, about eleven days.
inline constexpr double kMaxRunSeconds = 1e6;
// The most runs at a time (jobs, --jobs).
inline constexpr int kMaxJobs = 1024;

struct Sweep {
  std::vector<SweepInstance> instances;
  std::vector<SweepConfig> configs;
  std::vector<int> agents;
  std::vector<std::uint64_t> seeds{0};
  std::optional<double> time_limit;
  std::optional<int> jobs;

  // Every run, in order: instance, scenario, agents, config, seed. Throws
  // Error(UsageError) if two runs share a key (e.g. two configs' file stems).
  std::vector<Run> runs() const;
};

// Throws Error(ConfigError) with file:line:col on a bad sweep file. Map and
// scenario paths are relative to `data_dir` (`taut bench --data DIR`, by
// default the bundled maps/), config paths relative to the sweep file.
Sweep read_sweep_file(const std::string& path, const std::string& data_dir);

// A config given as a bundled name ("default") or a path ("x/my.toml",
// relative to `base_dir` unless absolute).
SweepConfig resolve_config(const std::string& name_or_path, const std::string& base_dir);

// "K/N" with 0 <= K < N; throws Error(UsageError) otherwise.
struct Shard {
  int index = 0, count = 1;
};
Shard parse_shard(const std::string& text);
// Every count-th run starting at index.
std::vector<Run> select_shard(const std::vector<Run>& runs, const Shard& shard);

}  // namespace taut::cli
