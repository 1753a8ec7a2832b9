#pragma once
// Smoother: turns the generator's grid plan into continuous trajectories
// (any-angle, fewer waypoints). It may introduce conflicts; a resolver after it
// repairs them.
#include <vector>

#include "taut/core/deadline.hpp"
#include "taut/core/plan.hpp"
#include "taut/core/problem.hpp"
#include "taut/plugin/plugin.hpp"

namespace taut {

class TAUT_API Smoother : public Plugin {
 public:
  static constexpr PluginKind kKind = PluginKind::Smoother;
  // `trajectories` holds one trajectory per agent on entry (the raw plan as
  // trajectories, or a previous smoother's output) and the smoothed ones on
  // return. Starts and goals must stay where they are.
  virtual Status smooth(const Problem& problem, const DiscretePlan& raw,
                        std::vector<Trajectory>& trajectories, Stats& stats,
                        const Deadline& deadline) = 0;
};

}  // namespace taut
