#include "priorities.hpp"

#include <algorithm>
#include <numeric>

namespace taut::pibt8 {

Priorities::Priorities(const Configuration& starts, const std::vector<const DistanceTable*>& tables,
                       std::vector<CellId> goals)
    : epsilon_(starts.size()), goals_(std::move(goals)) {
  std::uint32_t longest = 0;
  for (std::size_t i = 0; i < starts.size(); ++i)
    longest = std::max(longest, tables[i]->at(starts[i]));
  for (std::size_t i = 0; i < starts.size(); ++i)
    epsilon_[i] = float(tables[i]->at(starts[i]) / (double(longest) + 1.0));
}

void Priorities::advance(PriorityValues& values, const Configuration& config) const {
  for (std::size_t i = 0; i < config.size(); ++i)
    values[i] = config[i] == goals_[i] ? epsilon_[i] : values[i] + 1.0f;
}

void Priorities::order(const PriorityValues& values, std::vector<std::int32_t>& out) {
  out.resize(values.size());
  std::iota(out.begin(), out.end(), 0);
  std::sort(out.begin(), out.end(), [&values](std::int32_t a, std::int32_t b) {
    return values[a] > values[b] || (values[a] == values[b] && a < b);
  });
}

}  // namespace taut::pibt8
