#include "string_puller.hpp"

namespace taut::string_pull {

int last_move(const DiscretePlan& plan, int agent) {
  for (int k = plan.steps(); k > 0; --k)
    if (plan.configs[k][agent] != plan.configs[k - 1][agent]) return k;
  return 0;
}

std::vector<char> StringPuller::critical_steps(int agent) const {
  const int last = last_move(plan_, agent);
  std::vector<char> critical(last + 1, 0);
  if (index_ != nullptr)
    for (int s = 0; s <= last; ++s) critical[s] = index_->interacting(s, agent);
  critical[0] = critical[last] = 1;
  return critical;
}

bool StringPuller::segment_ok(int agent, int i, int j, double radius) const {
  const Vec2 a = position(agent, i), b = position(agent, j);
  if (!segment_clear(grid_, a, b, radius)) return false;
  if (index_ == nullptr) return true;
  // Every unit interval [s, s + 1] the segment spans, latest first (the part
  // that changed most since the last accepted j).
  const double span = j - i;
  for (int s = j - 1; s >= i; --s) {
    const Vec2 from = a + ((s - i) / span) * (b - a);
    const Vec2 to = a + ((s + 1 - i) / span) * (b - a);
    if (!index_->clear(agent, s, from, to, radius)) return false;
  }
  return true;
}

std::vector<int> StringPuller::pull(int agent, double radius) const {
  const std::vector<char> critical = critical_steps(agent);
  const int last = static_cast<int>(critical.size()) - 1;
  std::vector<int> kept{0};
  int i = 0;
  while (i < last) {
    int next_critical = i + 1;
    while (!critical[next_critical]) ++next_critical;
    int j;
    if (rule_ == PullRule::FirstFailure) {
      j = i + 1;  // the raw move
      while (j < next_critical && segment_ok(agent, i, j + 1, radius)) ++j;
    } else {
      j = next_critical;
      while (j > i + 1 && !segment_ok(agent, i, j, radius)) --j;
    }
    kept.push_back(j);
    i = j;
  }
  return kept;
}

Trajectory StringPuller::trajectory(int agent, const std::vector<int>& kept, double start_time) const {
  Trajectory t;
  t.waypoints.reserve(kept.size());
  for (int s : kept) {
    const Vec2 p = position(agent, s);
    t.waypoints.push_back({start_time + s, p.x(), p.y()});
  }
  return t;
}

}  // namespace taut::string_pull
