#pragma once
// The string_pull smoother's exact mode (`exact = true`): where the
// trajectories come from, which waypoints stay frozen, and the exact puller's
// passes (exact_puller.hpp). See README.md, "Exact mode".
#include <string>

#include "exact_puller.hpp"
#include "taut/core/plan.hpp"
#include "taut/core/problem.hpp"
#include "taut/core/status.hpp"
#include "taut/plugin/params.hpp"

namespace taut::string_pull {

// The collision-free set the passes start from.
enum class ExactStart {
  Raw,          // the raw grid plan
  SafetyAware,  // the paper's safety-aware pull, with every agent it makes collide back on its raw plan
  Input,        // the incoming trajectories (a previous smoother's), checked the same way
};

struct ExactModeOptions {
  ExactStart start = ExactStart::Raw;
  // false: the critical waypoints of the paper's rule stay (shortcuts may not
  // remove them), an ablation; true: they are pulled through when the exact
  // check allows.
  bool through_critical = true;
  ExactPullOptions pull;
};

// Reads the exact mode's keys (all optional).
void read_exact_options(const Params& params, ExactModeOptions& options);

struct StringPullOptions;

// Smooths into `trajectories`; adds passes, shortcuts_tried,
// shortcuts_accepted, start_fallbacks to `stats`.
Status smooth_exact(const Problem& problem, const DiscretePlan& raw, const StringPullOptions& options,
                    std::vector<Trajectory>& trajectories, Stats& stats, const Deadline& deadline);

}  // namespace taut::string_pull
