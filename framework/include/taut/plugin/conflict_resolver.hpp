#pragma once
// Conflict resolver: repairs the collisions that smoothing introduced. The
// raw grid plan is collision-free by the generator's contract, so a resolver
// can always fall back to it; a resolver never returns a colliding plan.
#include <vector>

#include "taut/core/deadline.hpp"
#include "taut/core/plan.hpp"
#include "taut/core/problem.hpp"
#include "taut/plugin/plugin.hpp"

namespace taut {

class TAUT_API ConflictResolver : public Plugin {
 public:
  static constexpr PluginKind kKind = PluginKind::Resolver;
  // On return `trajectories` passes taut::validate() with the agents' radii,
  // with every start and goal unchanged; or the status says why not.
  virtual Status resolve(const Problem& problem, const DiscretePlan& raw,
                         std::vector<Trajectory>& trajectories, Stats& stats,
                         const Deadline& deadline) = 0;
};

}  // namespace taut
