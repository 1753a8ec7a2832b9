#pragma once
// Configuration generator: plans the discrete grid configurations, one per
// time step, from the query's starts towards its goals.
//
// A generator object lives as long as its pipeline and may be asked many
// queries on the same grid (windowed planning): starts are the agents'
// current cells, goals may differ from the previous call, and query.horizon
// bounds the steps of one window. It may keep caches between calls (distance
// tables per goal) but must not assume that the next query continues the last.
#include "taut/core/deadline.hpp"
#include "taut/core/plan.hpp"
#include "taut/core/problem.hpp"
#include "taut/plugin/plugin.hpp"

namespace taut {

class TAUT_API ConfigurationGenerator : public Plugin {
 public:
  static constexpr PluginKind kKind = PluginKind::Generator;
  // Fills out.configs (configs[0] == starts) and out.reached_goals. Every
  // consecutive pair of configurations must be a legal, collision-free move
  // of disks of the agents' radii, and keep to problem.query.lanes (one-way
  // corridors, taut/core/lanes.hpp) when they are on. A window
  // (query.horizon > 0) plans exactly `horizon` steps, waiting at goals
  // reached early: fewer is refused. On a deadline, return Code::Timeout
  // with what was planned so far in `out`.
  virtual Status generate(const Problem& problem, DiscretePlan& out, const Deadline& deadline,
                          Stats& stats) = 0;
};

}  // namespace taut
