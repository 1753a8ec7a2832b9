#pragma once
// The "sipp" conflict resolver: repairs the collisions that smoothing
// introduced with safe-interval path planning (Phillips and Likhachev, ICRA
// 2011) in continuous time, falling back to the raw grid plan for what SIPP
// cannot fix; it never returns a colliding plan. See README.md.
#include "conflict_repair.hpp"
#include "taut/plugin/conflict_resolver.hpp"

namespace taut::sipp {

class SippResolver : public ConflictResolver {
 public:
  Status configure(const Params& params) override;
  Status resolve(const Problem& problem, const DiscretePlan& raw, std::vector<Trajectory>& trajectories,
                 Stats& stats, const Deadline& deadline) override;

  const RepairOptions& options() const { return options_; }

 private:
  RepairOptions options_;
};

}  // namespace taut::sipp
