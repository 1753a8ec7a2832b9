// The validator on random 8-connected walks over a large empty grid (one
// waypoint per step, or thinned to long pieces as after smoothing), and the
// O(N^2) check_pair loop it replaces, for the ratio.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include "taut/core/moves.hpp"
#include "taut/core/validator.hpp"

namespace {

using namespace taut;

// A grid sized for about 5 % occupancy.
Grid grid_for(int agents) {
  const int side = std::max(32, static_cast<int>(std::sqrt(agents / 0.05)));
  return Grid(side + side / 4, side - side / 4);
}

// Random walks from distinct cells; every `keep`-th waypoint is kept (plus the last).
std::vector<Trajectory> walks(const Grid& g, int agents, int steps, int keep, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::vector<CellId> cells(g.size());
  for (std::size_t c = 0; c < cells.size(); ++c) cells[c] = static_cast<CellId>(c);
  std::shuffle(cells.begin(), cells.end(), rng);
  std::uniform_int_distribution<int> pick(0, 8);
  std::vector<Trajectory> out(agents);
  for (int i = 0; i < agents; ++i) {
    int x = g.x_of(cells[i]), y = g.y_of(cells[i]);
    auto& w = out[i].waypoints;
    w.push_back({0.0, double(x), double(y)});
    for (int k = 1; k <= steps; ++k) {
      const Move m = kMoves[pick(rng)];
      if (move_allowed(g, x, y, m.dx, m.dy)) x += m.dx, y += m.dy;
      if (k % keep == 0 || k == steps) w.push_back({double(k), double(x), double(y)});
    }
  }
  return out;
}

void run_validate(benchmark::State& state, int keep, bool obstacles) {
  const int agents = static_cast<int>(state.range(0)), steps = static_cast<int>(state.range(1));
  const Grid g = grid_for(agents);
  const auto t = walks(g, agents, steps, keep, 42);
  const std::vector<double> radii(t.size(), 0.35);
  ValidatorOptions o;
  o.check_obstacles = obstacles;
  std::size_t conflicts = 0;
  for (auto _ : state) {
    const ValidationReport rep = validate(g, t, radii, o);
    conflicts = rep.conflicts.size();
    benchmark::DoNotOptimize(rep.min_pair_clearance);
  }
  state.counters["conflicts"] = static_cast<double>(conflicts);
  state.counters["map_cells"] = static_cast<double>(g.size());
}

void BM_ValidateWalks(benchmark::State& s) { run_validate(s, 1, true); }
void BM_ValidateWalksPairsOnly(benchmark::State& s) { run_validate(s, 1, false); }
void BM_ValidateLongPieces(benchmark::State& s) { run_validate(s, 10, true); }

void BM_BruteForcePairs(benchmark::State& state) {
  const int agents = static_cast<int>(state.range(0)), steps = static_cast<int>(state.range(1));
  const Grid g = grid_for(agents);
  const auto t = walks(g, agents, steps, 1, 42);
  std::size_t conflicts = 0;
  for (auto _ : state) {
    conflicts = 0;
    for (std::size_t i = 0; i < t.size(); ++i)
      for (std::size_t j = i + 1; j < t.size(); ++j)
        conflicts += check_pair(t[i], t[j], 0.35, 0.35).has_value();
  }
  state.counters["conflicts"] = static_cast<double>(conflicts);
}

#define TAUT_SIZES ->Args({1000, 200})->Args({10000, 200})->Unit(benchmark::kMillisecond)
BENCHMARK(BM_ValidateWalks) TAUT_SIZES;
BENCHMARK(BM_ValidateWalksPairsOnly) TAUT_SIZES;
BENCHMARK(BM_ValidateLongPieces) TAUT_SIZES;
BENCHMARK(BM_BruteForcePairs)->Args({1000, 200})->Unit(benchmark::kMillisecond)->Iterations(1);

}  // namespace

BENCHMARK_MAIN();
