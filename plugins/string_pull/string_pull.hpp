#pragma once
// The "string_pull" smoother: safety-aware string pulling of the PiBT grid
// plan into any-angle trajectories (Chakravarty et al., "A Scalable
// Post-Processing Pipeline for Large-Scale Free-Space Multi-Agent Path
// Planning with PiBT", Sec. 3.2, Algorithm 1). See README.md and
// string_puller.hpp.
#include "exact_mode.hpp"
#include "string_puller.hpp"
#include "taut/plugin/smoother.hpp"

namespace taut::string_pull {

struct StringPullOptions {
  // false: plain string pulling (no critical waypoints, no critical regions),
  // the paper's "ignoring critical regions" ablation.
  bool critical_regions = true;
  PullRule rule = PullRule::FirstFailure;  // "first_failure" (Algorithm 1) or "farthest"
  int interaction_hops = 2;  // agents this close (Chebyshev, cells) interact directly
  int region_hops = 1;       // an agent's critical region: cells this close to it
  bool lower_bound = false;  // add the any-angle lower bound to the stats
  bool count_intersections = true;  // add intersections_introduced to the stats
  // true: exact string pulling (exact_puller.hpp) instead of the paper's rule;
  // critical regions then only matter to `start = "safety_aware"` and to
  // `through_critical = false`.
  bool exact = false;
  ExactModeOptions exact_options;
};

class StringPullSmoother : public Smoother {
 public:
  StringPullSmoother() = default;
  explicit StringPullSmoother(const StringPullOptions& options) : options_(options) {}

  Status configure(const Params& params) override;
  // Smooths the raw plan (not the incoming trajectories, which it replaces).
  Status smooth(const Problem& problem, const DiscretePlan& raw, std::vector<Trajectory>& trajectories,
                Stats& stats, const Deadline& deadline) override;

  const StringPullOptions& options() const { return options_; }

 private:
  // raw_length, length, reduction, and the optional intersections and bound.
  void add_stats(const Problem& problem, const DiscretePlan& raw, const std::vector<Trajectory>& trajectories,
                 Stats& stats) const;

  StringPullOptions options_;
};

}  // namespace taut::string_pull
