#pragma once
// PIBT's dynamic priorities (Okumura et al., AIJ 2022, Section 4): the
// number of steps since the agent last reached its goal plus a fraction
// epsilon_i in [0, 1) that grows with its initial distance (farther agents
// first among equals), reset to epsilon_i when the agent is at its goal.
#include <cstdint>
#include <vector>

#include "distance_table.hpp"
#include "taut/core/plan.hpp"

namespace taut::pibt8 {

using PriorityValues = std::vector<float>;

class Priorities {
 public:
  Priorities() = default;
  Priorities(const Configuration& starts, const std::vector<const DistanceTable*>& tables,
             std::vector<CellId> goals);

  PriorityValues initial() const { return epsilon_; }
  // The priorities one step later, with the agents at `config`.
  void advance(PriorityValues& values, const Configuration& config) const;
  // Agents sorted by decreasing priority (ties by index).
  static void order(const PriorityValues& values, std::vector<std::int32_t>& out);

 private:
  PriorityValues epsilon_;
  std::vector<CellId> goals_;
};

}  // namespace taut::pibt8
