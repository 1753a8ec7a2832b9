#include "refiner.hpp"

#include <algorithm>
#include <cmath>

#include "occupancy_index.hpp"
#include "space_time_astar.hpp"
#include "splitmix.hpp"

namespace taut::pibt8 {

namespace {
using Path = std::vector<CellId>;

// Agent i's path up to its arrival (the step after it is last away from
// its goal).
Path path_of(const std::vector<Configuration>& configs, std::size_t i, CellId goal) {
  std::size_t a = configs.size() - 1;
  while (a > 0 && configs[a - 1][i] == goal) --a;
  Path p(a + 1);
  for (std::size_t t = 0; t <= a; ++t) p[t] = configs[t][i];
  return p;
}

// Drops the waits at the goal that end a path (it rests there anyway).
void trim(Path& p, CellId goal) {
  while (p.size() > 1 && p[p.size() - 2] == goal) p.pop_back();
}

std::int64_t path_cost(const GridMoves& moves, CellId goal, const Path& p) {
  std::int64_t c = 0;
  for (std::size_t t = 1; t < p.size(); ++t) c += step_cost(moves, goal, p[t - 1], p[t]);
  return c;
}

std::uint64_t below(std::uint64_t& rng, std::uint64_t n) { return splitmix64(rng) % n; }
}  // namespace

PlanMeasures measure_plan(const GridMoves& moves, const std::vector<CellId>& goals,
                          const std::vector<Configuration>& configs) {
  PlanMeasures m;
  for (std::size_t i = 0; i < goals.size(); ++i) {
    const Path p = path_of(configs, i, goals[i]);
    m.cost += path_cost(moves, goals[i], p);
    m.sum_of_costs += std::int64_t(p.size()) - 1;
    for (std::size_t t = 1; t < p.size(); ++t)
      if (p[t] != p[t - 1])
        m.length += moves.x_of(p[t]) != moves.x_of(p[t - 1]) && moves.y_of(p[t]) != moves.y_of(p[t - 1])
                        ? std::sqrt(2.0)
                        : 1.0;
  }
  return m;
}

Refiner::Refiner(const GridMoves& moves, const MoveTable& collisions, std::vector<CellId> goals,
                 std::vector<const DistanceTable*> tables, RefineOptions options)
    : moves_(moves),
      collisions_(collisions),
      goals_(std::move(goals)),
      tables_(std::move(tables)),
      options_(options) {}

RefineResult Refiner::refine(std::vector<Configuration>& configs, const Deadline& deadline) {
  RefineResult result;
  const std::size_t n = goals_.size();
  if (configs.empty() || n == 0) return result;
  std::vector<Path> paths(n);
  std::vector<std::int64_t> cost(n), lower(n);
  OccupancyIndex index(moves_, n);
  for (std::size_t i = 0; i < n; ++i) {
    paths[i] = path_of(configs, i, goals_[i]);
    cost[i] = path_cost(moves_, goals_[i], paths[i]);
    lower[i] = tables_[i]->at(paths[i].front());
    result.cost_before += cost[i];
    index.insert(int(i), paths[i]);
  }
  result.cost_after = result.cost_before;
  std::int64_t lower_total = 0;
  for (const std::int64_t l : lower) lower_total += l;
  SpaceTimeAstar astar(moves_, collisions_);
  std::uint64_t rng = options_.seed ^ 0xA0761D6478BD642Full;
  std::vector<std::int32_t> order(n), group, marks(n, 0);
  for (std::size_t i = 0; i < n; ++i) order[i] = std::int32_t(i);
  std::size_t next = n;  // place in `order`; n: reshuffle
  const std::size_t max_group = std::max<std::size_t>(1, std::min<std::size_t>(options_.max_group, n));
  std::vector<Path> fresh;
  OccupancyIndex::Near near[OccupancyIndex::kMaxNear];
  std::int32_t mark = 0;

  while (!deadline.expired() &&
         (options_.max_iterations == 0 || result.iterations < options_.max_iterations)) {
    if (result.cost_after == lower_total) break;  // every agent at its distance: optimal
    ++result.iterations;
    const std::size_t size = 1 + below(rng, max_group);
    group.clear();
    if (result.iterations % 2 == 0 && n > 1) {
      // Agent-based: the most delayed of a few random agents and the agents
      // found near its path, in the order met.
      std::int32_t seed_agent = std::int32_t(below(rng, n));
      for (int k = 0; k < 7; ++k) {
        const std::int32_t a = std::int32_t(below(rng, n));
        if (cost[a] - lower[a] > cost[seed_agent] - lower[seed_agent]) seed_agent = a;
      }
      ++mark;
      marks[seed_agent] = mark;
      group.push_back(seed_agent);
      const Path& p = paths[seed_agent];
      for (std::size_t t = 0; t < p.size() && group.size() < size; ++t) {
        const int count = index.near(p[t], std::int64_t(t), near);
        for (int k = 0; k < count && group.size() < size; ++k)
          if (marks[near[k].agent] != mark) {
            marks[near[k].agent] = mark;
            group.push_back(near[k].agent);
          }
      }
    } else {
      // Random: the next piece of a seeded shuffle of all agents (those at
      // their distance too: moving aside at no cost can free a delayed one).
      for (std::size_t k = 0; k < size; ++k) {
        if (next >= n) {
          for (std::size_t m = n - 1; m > 0; --m) std::swap(order[m], order[below(rng, m + 1)]);
          next = 0;
        }
        group.push_back(order[next++]);
      }
      std::sort(group.begin(), group.end());
      group.erase(std::unique(group.begin(), group.end()), group.end());
    }
    for (std::size_t m = group.size() - 1; m > 0; --m)
      std::swap(group[m], group[below(rng, m + 1)]);

    std::int64_t old_cost = 0, rest_lower = 0;
    for (const std::int32_t a : group) {
      old_cost += cost[a];
      rest_lower += lower[a];
      index.erase(a, paths[a]);
    }
    fresh.resize(group.size());
    std::int64_t new_cost = 0;
    std::size_t planned = 0;
    for (; planned < group.size(); ++planned) {
      const std::int32_t a = group[planned];
      rest_lower -= lower[a];
      std::int64_t c = 0;
      if (!astar.plan(paths[a].front(), goals_[a], *tables_[a], index,
                      old_cost - new_cost - rest_lower, options_.max_expansions, deadline,
                      fresh[planned], c)) {
        // No cheaper path found: keep the old one if it still fits among
        // the group's agents replanned so far (checked by the same rule;
        // the first agent's always does).
        if (deadline.expired() || (planned > 0 && !astar.fits(paths[a], index))) break;
        fresh[planned] = paths[a];
      }
      trim(fresh[planned], goals_[a]);
      new_cost += path_cost(moves_, goals_[a], fresh[planned]);  // <= c (see plan())
      index.insert(a, fresh[planned]);
    }
    const bool keep = planned == group.size() && new_cost <= old_cost;
    for (std::size_t k = 0; k < planned; ++k) index.erase(group[k], fresh[k]);
    for (std::size_t k = 0; k < group.size(); ++k) {
      const std::int32_t a = group[k];
      if (keep) {
        paths[a].swap(fresh[k]);
        cost[a] = path_cost(moves_, goals_[a], paths[a]);
      }
      index.insert(a, paths[a]);
    }
    if (keep) {
      ++result.accepted;
      result.improved += new_cost < old_cost;
      result.cost_after += new_cost - old_cost;
    }
    if (options_.record_costs) {
      std::int64_t total = 0;
      for (const std::int64_t c : cost) total += c;
      result.costs.push_back(total);
    }
  }
  result.expansions = astar.expansions();

  std::size_t makespan = 0;
  for (const Path& p : paths) makespan = std::max(makespan, p.size() - 1);
  configs.assign(makespan + 1, Configuration(n));
  for (std::size_t t = 0; t <= makespan; ++t)
    for (std::size_t i = 0; i < n; ++i) configs[t][i] = paths[i][std::min(t, paths[i].size() - 1)];
  return result;
}

}  // namespace taut::pibt8
