// The problems the contract suites build in code (see cases.hpp): hand-made
// conflicts, random queries, a greedy disk-safe raw planner and a naive
// string puller.
#include <algorithm>
#include <cmath>
#include <deque>
#include <random>
#include <stdexcept>
#include <string>

#include "taut/core/geometry.hpp"
#include "taut/core/moves.hpp"
#include "taut/core/validator.hpp"
#include "taut/testing/cases.hpp"

namespace taut::testing {

namespace {

Vec2 centre(const Grid& g, CellId c) { return cell_centre(g, c); }

// Hop distances to `goal` over legal 8-connected moves.
std::vector<int> hops_to(const Grid& g, CellId goal) {
  std::vector<int> d(g.size(), -1);
  std::deque<CellId> q{goal};
  d[goal] = 0;
  while (!q.empty()) {
    const CellId c = q.front();
    q.pop_front();
    for (int m = 1; m < 9; ++m) {
      const int x = g.x_of(c), y = g.y_of(c);
      // Moves are symmetric, so the reverse move's legality is the same.
      if (!move_allowed(g, x, y, kMoves[m].dx, kMoves[m].dy)) continue;
      const CellId n = g.id(x + kMoves[m].dx, y + kMoves[m].dy);
      if (d[n] < 0) {
        d[n] = d[c] + 1;
        q.push_back(n);
      }
    }
  }
  return d;
}

Trajectory line(std::initializer_list<Waypoint> w) { return Trajectory{std::vector<Waypoint>(w)}; }

}  // namespace

std::vector<double> radii_of(const Query& q) {
  std::vector<double> r;
  for (const Agent& a : q.agents) r.push_back(a.radius);
  return r;
}

DiscretePlan plan_from_paths(const Grid& g, const std::vector<std::vector<Cell>>& paths) {
  std::size_t steps = 0;
  for (const auto& p : paths) steps = std::max(steps, p.size());
  DiscretePlan plan;
  for (std::size_t k = 0; k < steps; ++k) {
    Configuration c;
    for (const auto& p : paths) c.push_back(g.id(p[std::min(k, p.size() - 1)]));
    plan.configs.push_back(c);
  }
  plan.reached_goals = true;
  return plan;
}

Query query_for_plan(const DiscretePlan& plan, std::vector<double> radii, double start_time) {
  Query q;
  for (std::size_t i = 0; i < plan.agents(); ++i) {
    q.agents.push_back({static_cast<int>(i), radii[i % radii.size()]});
    q.starts.push_back(plan.configs.front()[i]);
    q.goals.push_back(plan.configs.back()[i]);
  }
  q.start_time = start_time;
  return q;
}

DiscretePlan greedy_raw_plan(const Grid& g, Query& query, int max_steps) {
  const std::size_t n = query.size();
  std::vector<std::vector<int>> dist;
  for (CellId goal : query.goals) dist.push_back(hops_to(g, goal));
  DiscretePlan plan;
  plan.configs.push_back(query.starts);
  for (int step = 0; step < max_steps; ++step) {
    const Configuration& cur = plan.configs.back();
    bool all_home = true;
    for (std::size_t i = 0; i < n; ++i) all_home = all_home && cur[i] == query.goals[i];
    if (all_home) break;
    Configuration next = cur;
    std::vector<char> fixed(n, 0);
    std::vector<std::size_t> order(n);
    for (std::size_t i = 0; i < n; ++i) order[i] = i;
    std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
      return dist[a][cur[a]] > dist[b][cur[b]];
    });
    for (std::size_t i : order) {
      fixed[i] = 1;
      if (cur[i] == query.goals[i]) continue;
      const int x = g.x_of(cur[i]), y = g.y_of(cur[i]);
      std::vector<std::pair<int, CellId>> options;
      for (int m = 1; m < 9; ++m) {
        if (!move_allowed(g, x, y, kMoves[m].dx, kMoves[m].dy)) continue;
        const CellId c = g.id(x + kMoves[m].dx, y + kMoves[m].dy);
        if (dist[i][c] >= 0 && dist[i][c] < dist[i][cur[i]]) options.emplace_back(dist[i][c], c);
      }
      std::stable_sort(options.begin(), options.end(),
                       [](const auto& a, const auto& b) { return a.first < b.first; });
      for (const auto& [d, c] : options) {
        bool ok = true;
        const Vec2 p0 = centre(g, cur[i]), p1 = centre(g, c);
        for (std::size_t j = 0; j < n && ok; ++j) {
          if (j == i) continue;
          if (cur[j] == c || next[j] == c) ok = false;  // occupied now, or claimed
          const Vec2 q0 = centre(g, cur[j]), q1 = fixed[j] ? centre(g, next[j]) : q0;
          const double R = query.agents[i].radius + query.agents[j].radius;
          const RelativeMotion rel{p0 - q0, (p1 - p0) - (q1 - q0), 1.0};
          if (piece_contact(rel, R).min_distance < R + 1e-9) ok = false;
        }
        if (ok) {
          next[i] = c;
          break;
        }
      }
    }
    if (next == cur) break;  // nobody can move: the rest stay where they are
    plan.configs.push_back(next);
  }
  plan.reached_goals = true;
  query.goals = plan.configs.back();
  return plan;
}

std::vector<Trajectory> naive_pull(const Grid& g, const Query& query, const DiscretePlan& raw) {
  std::vector<Trajectory> out(query.size());
  for (std::size_t i = 0; i < query.size(); ++i) {
    const std::vector<CellId> path = raw.path(i);
    int last = 0;
    for (int k = 1; k < static_cast<int>(path.size()); ++k)
      if (path[k] != path[k - 1]) last = k;
    auto& w = out[i].waypoints;
    auto add = [&](int k) {
      const Vec2 p = centre(g, path[k]);
      w.push_back({query.start_time + k, p.x(), p.y()});
    };
    add(0);
    for (int k = 0; k < last;) {
      int next = k + 1;
      for (int j = last; j > k + 1; --j)
        if (segment_clear(g, centre(g, path[k]), centre(g, path[j]), query.agents[i].radius)) {
          next = j;
          break;
        }
      add(next);
      k = next;
    }
  }
  return out;
}

ResolverCase diagonal_crossing_case() {
  ResolverCase c;
  c.name = "diagonal_crossing";
  c.grid = Grid(9, 6);
  // A: along row 0, then down column 6. B: up column 0, along row 1, up.
  std::vector<Cell> a, b;
  for (int x = 0; x <= 6; ++x) a.push_back({x, 0});
  for (int y = 1; y <= 5; ++y) a.push_back({6, y});
  for (int y = 5; y >= 1; --y) b.push_back({0, y});
  for (int x = 1; x <= 5; ++x) b.push_back({x, 1});
  b.push_back({5, 0});
  c.raw = plan_from_paths(c.grid, {a, b});
  c.query = query_for_plan(c.raw, {0.35});
  // Straightened, the two cross near (3.3, 2.7) about 0.45 time units apart.
  c.input = {line({{0, 0, 0}, {11, 6, 5}}), line({{0, 0, 5}, {10, 5, 0}})};
  return c;
}

ResolverCase head_on_case() {
  ResolverCase c;
  c.name = "head_on";
  c.grid = Grid(7, 3);
  for (int x = 0; x < 7; ++x) {
    c.grid.set_blocked(x, 2, true);
    if (x != 3) c.grid.set_blocked(x, 0, true);
  }
  // B steps into the bay (3, 0) and lets A pass; A waits once at (2, 1).
  const std::vector<Cell> a{{0, 1}, {1, 1}, {2, 1}, {2, 1}, {2, 1}, {3, 1}, {4, 1}, {5, 1}, {6, 1}};
  const std::vector<Cell> b{{6, 1}, {5, 1}, {4, 1}, {3, 1}, {3, 0}, {3, 0}, {3, 0},
                            {3, 1}, {2, 1}, {1, 1}, {0, 1}};
  c.raw = plan_from_paths(c.grid, {a, b});
  c.query = query_for_plan(c.raw, {0.35});
  // Straightened along the corridor, they meet head-on.
  c.input = {line({{0, 0, 1}, {8, 6, 1}}), line({{0, 6, 1}, {10, 0, 1}})};
  return c;
}

namespace {

// One seeded attempt at a random grid and query; false if it does not fit.
bool try_random_query(int width, int height, int agents, std::uint64_t s, Grid& grid, Query& q,
                      const std::vector<double>& radii) {
  std::mt19937_64 rng(s);
  Grid g(width, height);
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x)
      if (rng() % 100 < 15) g.set_blocked(x, y, true);
  std::vector<CellId> free;
  for (CellId i = 0; i < static_cast<CellId>(g.size()); ++i)
    if (g.free(i)) free.push_back(i);
  if (static_cast<int>(free.size()) < 3 * agents) return false;
  q = Query{};
  std::vector<char> used_start(g.size(), 0), used_goal(g.size(), 0);
  for (int i = 0; i < agents; ++i) {
    CellId st;
    do st = free[rng() % free.size()];
    while (used_start[st]);
    const std::vector<int> d = hops_to(g, st);
    CellId gl;
    int tries = 0;
    do gl = free[rng() % free.size()];
    while ((used_goal[gl] || d[gl] < 0 || gl == st) && ++tries < 1000);
    if (tries >= 1000) return false;
    used_start[st] = used_goal[gl] = 1;
    q.agents.push_back({i, radii[i % radii.size()]});
    q.starts.push_back(st);
    q.goals.push_back(gl);
  }
  grid = std::move(g);
  return true;
}

}  // namespace

void random_query(int width, int height, int agents, std::uint64_t seed, Grid& grid, Query& query,
                  std::vector<double> radii) {
  for (std::uint64_t s = seed; s < seed + 64; ++s)
    if (try_random_query(width, height, agents, s, grid, query, radii)) return;
  throw std::runtime_error("random_query: no seed fits " + std::to_string(agents) + " agents");
}

ResolverCase random_case(int width, int height, int agents, std::uint64_t seed,
                         std::vector<double> radii, double start_time) {
  ResolverCase c;
  for (std::uint64_t s = seed; s < seed + 64; ++s) {
    Grid g;
    Query q;
    if (!try_random_query(width, height, agents, s, g, q, radii)) continue;
    q.start_time = start_time;
    DiscretePlan raw = greedy_raw_plan(g, q);
    std::vector<Trajectory> input = naive_pull(g, q, raw);
    if (validate(g, input, radii_of(q)).conflicts.empty()) continue;
    c.name = "random_" + std::to_string(width) + "x" + std::to_string(height) + "_seed" + std::to_string(s);
    c.grid = std::move(g);
    c.query = std::move(q);
    c.raw = std::move(raw);
    c.input = std::move(input);
    break;
  }
  return c;
}

}  // namespace taut::testing
