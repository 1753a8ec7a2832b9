#include "common/random_trajectories.hpp"

#include <algorithm>
#include <random>
#include <stdexcept>

#include "taut/core/moves.hpp"

namespace taut::test_support {

Grid random_grid(int width, int height, double density, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::bernoulli_distribution blocked(density);
  Grid g(width, height);
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x) g.set_blocked(x, y, blocked(rng));
  return g;
}

std::vector<Trajectory> random_walks(const Grid& grid, int agents, int steps, std::uint64_t seed,
                                     double start_time) {
  std::mt19937_64 rng(seed);
  std::vector<CellId> cells;
  for (CellId c = 0; c < static_cast<CellId>(grid.size()); ++c)
    if (grid.free(c)) cells.push_back(c);
  if (cells.size() < static_cast<std::size_t>(agents))
    throw std::invalid_argument("random_walks: more agents than free cells");
  std::shuffle(cells.begin(), cells.end(), rng);
  std::uniform_int_distribution<int> pick(0, static_cast<int>(kMoves.size()) - 1);
  std::vector<Trajectory> out(agents);
  for (int i = 0; i < agents; ++i) {
    int x = grid.x_of(cells[i]), y = grid.y_of(cells[i]);
    out[i].waypoints.push_back({start_time, double(x), double(y)});
    for (int k = 1; k <= steps; ++k) {
      const Move m = kMoves[pick(rng)];
      if (move_allowed(grid, x, y, m.dx, m.dy)) x += m.dx, y += m.dy;
      out[i].waypoints.push_back({start_time + k, double(x), double(y)});
    }
  }
  return out;
}

std::vector<Trajectory> thin_waypoints(const std::vector<Trajectory>& trajectories, double keep,
                                       std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::bernoulli_distribution keep_it(keep);
  std::vector<Trajectory> out(trajectories.size());
  for (std::size_t i = 0; i < trajectories.size(); ++i) {
    const auto& w = trajectories[i].waypoints;
    for (std::size_t k = 0; k < w.size(); ++k)
      if (k == 0 || k + 1 == w.size() || keep_it(rng)) out[i].waypoints.push_back(w[k]);
  }
  return out;
}

std::vector<Trajectory> random_motions(int agents, const MotionOptions& o, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_int_distribution<int> count(o.min_waypoints, o.max_waypoints);
  std::uniform_real_distribution<double> start(o.t_min, o.t_max), gap(0.0, o.max_gap);
  std::uniform_real_distribution<double> px(o.x_lo, o.x_hi), py(o.y_lo, o.y_hi);
  std::bernoulli_distribution wait(o.wait_probability);
  std::vector<Trajectory> out(agents);
  for (auto& traj : out) {
    const int n = count(rng);
    double t = start(rng);
    Waypoint w{t, px(rng), py(rng)};
    traj.waypoints.push_back(w);
    for (int k = 1; k < n; ++k) {
      w.t += std::max(1e-3, gap(rng));
      if (!wait(rng)) w.x = px(rng), w.y = py(rng);
      traj.waypoints.push_back(w);
    }
  }
  return out;
}

double distance_at(const Trajectory& a, const Trajectory& b, double t) {
  return (a.at(t) - b.at(t)).norm();
}

}  // namespace taut::test_support
