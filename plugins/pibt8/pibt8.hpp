#pragma once
// The "pibt8" configuration generator: PIBT on the 8-connected grid (or the
// 4-connected one) with disk-safe moves, driven step by step or by LaCAM.
// See README.md, pibt.hpp and lacam.hpp.
#include <cstdint>
#include <string>
#include <vector>

#include "distance_cache.hpp"
#include "guidance.hpp"
#include "pibt.hpp"
#include "taut/plugin/configuration_generator.hpp"

namespace taut::pibt8 {

enum class Search { Lacam, None };

struct Pibt8Options {
  int connectivity = 8;
  Search search = Search::Lacam;
  // Plan length cap. 0: none for LaCAM (search_mb and the deadline bound
  // it); 8 * (width + height) + 4 * the longest start-to-goal distance
  // (cells) for plain PIBT.
  std::int64_t max_steps = 0;
  std::int64_t max_nodes = 0;  // LaCAM configurations; 0: no cap but search_mb
  double search_mb = 1024.0;   // LaCAM's memory budget
  // LaCAM* (lacam.hpp): after the first solution, improve it for up to
  // anytime_seconds from the start of generate() (0: until the deadline,
  // max_nodes or search_mb).
  bool anytime = false;
  double anytime_seconds = 5.0;
  // Refiner (refiner.hpp): after LaCAM's first solution, large neighbourhood
  // search until anytime_seconds (LaCAM* then stops at its first solution),
  // the deadline or refine_iterations groups.
  bool refine = false;
  int refine_group = 4;                  // agents replanned together, at most
  std::int64_t refine_iterations = 0;    // groups tried (0: until the budget)
  std::int64_t refine_expansions = 5000;  // per single-agent search
  std::int64_t seed = 0;
  // Every table, this query's included, as they hold (not as they might):
  // past it, tables of earlier queries are dropped and this query's biggest
  // searches forgotten (searched again when asked); a query is refused only
  // when its tables do not fit even so.
  double table_cache_mb = 4096.0;
  int table_threads = 0;          // threads building distance tables (0: one per core)
  // Complete every new table at once (no open searches kept: 2 bytes per
  // cell each): lifelong runs with thousands of goals in use.
  bool eager_tables = false;
  bool clearing = true;
  bool waiting = true;
  bool swap = true;  // PIBT's swap operation (pibt.hpp); false for ablations
  // Candidates: among the moves on a shortest grid path, the least Euclidean
  // detour first (PibtOptions::straight), for plans that are smoothed.
  bool straight = false;
  // One-shot 8-connected LaCAM without a solution after this many agent
  // steps of PIBT (calls x agents) starts again with 4-connected moves
  // (README.md, "Fallback"); 0: never.
  std::int64_t fallback_steps = 4000000;
  // Traffic-aware guide paths (guidance.hpp) rank the candidates of
  // windowed queries (horizon > 0); one-shot queries ignore it.
  bool guidance = false;
  GuidanceOptions guide;
  // Only for tests: false drops the disk-safe rule (vertex and swap checks
  // only), which is not collision-free for disks. Not a parameter.
  bool disk_rule = true;
};

class Pibt8Generator : public ConfigurationGenerator {
 public:
  Pibt8Generator() = default;
  explicit Pibt8Generator(const Pibt8Options& options) : options_(options) {}

  Status configure(const Params& params) override;
  Status generate(const Problem& problem, DiscretePlan& out, const Deadline& deadline,
                  Stats& stats) override;

  const Pibt8Options& options() const { return options_; }
  // Plain PIBT's step cap for a query on `grid` whose longest start-to-goal
  // distance is `longest_distance` cells (when query.horizon is 0).
  std::int64_t step_cap(const Grid& grid, double longest_distance) const;
  const DistanceCache& cache() const { return cache_; }
  const Guidance& guidance() const { return guidance_; }

 private:
  // Agent i's table in tables[i]; `longest` is the largest start-to-goal
  // distance in cells. NoSolution names an agent whose goal is unreachable.
  std::size_t table_budget() const;  // table_cache_mb in bytes
  // OutOfMemory: the tables need `bytes` `when` (a phrase), past the budget.
  Status tables_do_not_fit(const Problem& problem, std::size_t bytes, const std::string& when) const;
  Status fetch_tables(const Problem& problem, int connectivity, const Deadline& deadline,
                      std::vector<const DistanceTable*>& tables, double& longest, Stats& stats);
  // generate() with these moves; LaCAM stops unsolved after `max_calls`
  // PIBT calls (0: no cap), saying so in `capped`.
  Status plan(const Problem& problem, int connectivity, std::int64_t max_calls,
              DiscretePlan& out, const Deadline& deadline, Stats& stats, bool& capped);

  Pibt8Options options_;
  DistanceCache cache_;
  Guidance guidance_;  // kept across windows, like the tables
  CrowdMap crowds_;    // the guide paths' crowd costs, measured per window
};

}  // namespace taut::pibt8
