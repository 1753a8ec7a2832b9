// pibt8 speed on Berlin_1_256 (random-20 scenario):
//  - PIBT steps at 1,000 agents, 8- and 4-connected, distance tables built
//    beforehand; "agent_step" is seconds per agent per step over whole runs
//    from the starts until every agent is at its goal; and the same instance
//    solved by LaCAM.
//  - one distance table per goal (two-queue canonical Dijkstra), reusing
//    memory and as the cache keeps them, with a binary-heap Dijkstra on the
//    same integer costs over all eight moves for comparison in the same run.
// Run from the source root; quote medians (--benchmark_repetitions=5).
#include <benchmark/benchmark.h>

#include <functional>
#include <memory>
#include <queue>

#include "distance_cache.hpp"
#include "lacam.hpp"
#include "move_table.hpp"
#include "pibt.hpp"
#include "priorities.hpp"
#include "taut/io/instance.hpp"
#include "taut/io/movingai.hpp"

namespace {

using namespace taut::pibt8;

const taut::Grid& berlin() {
  static const taut::Grid g =
      taut::read_movingai_map(std::string(TAUT_SOURCE_DIR) + "/maps/Berlin_1_256.map");
  return g;
}

taut::Query berlin_query(int agents) {
  const auto scen =
      taut::read_scenario(std::string(TAUT_SOURCE_DIR) + "/maps/Berlin_1_256-random-20.scen");
  return taut::query_from_scenario(berlin(), scen, agents, 0.35);
}

struct Setup {
  taut::Query query;
  DistanceCache cache;
  std::vector<const DistanceTable*> tables;
  MoveTable collisions;
  Setup(int agents, int connectivity) : query(berlin_query(agents)) {
    cache.attach(berlin(), connectivity);
    cache.begin_query();
    for (taut::CellId g : query.goals) {
      bool built = false;
      tables.push_back(&cache.get(g, built));
    }
    collisions = MoveTable(2 * query.max_radius());
  }
};

// Plain PIBT from the starts until every agent is at its goal; one step is
// the priority order, the PIBT call and the priority update.
void BM_PibtStep(benchmark::State& state) {
  const int connectivity = int(state.range(0));
  const int agents = int(state.range(1));
  Setup s(agents, connectivity);
  Pibt pibt(s.cache.moves(), s.collisions, s.query.goals, s.tables, 1);
  const Priorities priorities(s.query.starts, s.tables, s.query.goals);
  std::int64_t agent_steps = 0, runs = 0;
  std::vector<std::int32_t> order;
  taut::Configuration cur, next;
  for (auto _ : state) {
    cur = s.query.starts;
    PriorityValues values = priorities.initial();
    int steps = 0;
    while (cur != s.query.goals && steps < 20000) {
      Priorities::order(values, order);
      pibt.next(cur, order, {}, next);
      priorities.advance(values, next);
      cur.swap(next);
      ++steps;
    }
    benchmark::DoNotOptimize(cur.data());
    agent_steps += std::int64_t(steps) * agents;
    ++runs;
  }
  state.counters["steps"] = double(agent_steps) / agents / double(runs);
  state.counters["agent_step"] = benchmark::Counter(
      double(agent_steps), benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}
BENCHMARK(BM_PibtStep)
    ->ArgNames({"connectivity", "agents"})
    ->Args({8, 1000})
    ->Args({4, 1000})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

// The same instance solved by LaCAM (distance tables excluded).
void BM_LacamSolve(benchmark::State& state) {
  const int connectivity = int(state.range(0));
  const int agents = int(state.range(1));
  Setup s(agents, connectivity);
  Pibt pibt(s.cache.moves(), s.collisions, s.query.goals, s.tables, 1);
  const Priorities priorities(s.query.starts, s.tables, s.query.goals);
  LacamResult result;
  for (auto _ : state) {
    Lacam lacam(pibt, s.cache.moves(), priorities, s.query.goals, 1);
    lacam.search(s.query.starts, {}, taut::Deadline::never(), result);
    benchmark::DoNotOptimize(result.path.data());
  }
  state.counters["solved"] = result.solved;
  state.counters["steps"] = double(result.path.size()) - 1;
  state.counters["nodes"] = double(result.nodes);
}
BENCHMARK(BM_LacamSolve)
    ->ArgNames({"connectivity", "agents"})
    ->Args({8, 1000})
    ->Args({4, 1000})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

std::vector<taut::CellId> berlin_goals() { return berlin_query(64).goals; }

void BM_DistanceTable(benchmark::State& state) {
  const GridMoves moves(berlin(), int(state.range(0)));
  const auto goals = berlin_goals();
  DistanceTableBuilder builder;
  std::size_t k = 0, bytes = 0;
  for (auto _ : state) {
    DistanceTable t = builder.build(moves, goals[k++ % goals.size()]);
    bytes = t.bytes();
    benchmark::DoNotOptimize(t.at(0));
  }
  state.counters["bytes_per_cell"] = double(bytes) / double(berlin().size());
}
BENCHMARK(BM_DistanceTable)->ArgName("connectivity")->Arg(8)->Arg(4)->Unit(benchmark::kMillisecond);

// As the cache keeps them: every table in memory never used before (its
// first-touch page faults included), 128 goals per iteration, nothing freed.
void BM_DistanceTableRetained(benchmark::State& state) {
  const GridMoves moves(berlin(), 8);
  const auto goals = berlin_query(128).goals;
  DistanceTableBuilder builder;
  static std::vector<DistanceTable> kept;
  for (auto _ : state)
    for (taut::CellId g : goals) kept.push_back(builder.build(moves, g));
  // Seconds per table.
  state.counters["per_table"] =
      benchmark::Counter(double(state.iterations()) * double(goals.size()),
                         benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}
BENCHMARK(BM_DistanceTableRetained)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(4);

// A query's tables as the generator first searches them: one lazy table per
// goal, searched until the agent's start is final (memory fresh each time).
void BM_TablesToStarts(benchmark::State& state) {
  const GridMoves moves(berlin(), 8);
  const taut::Query q = berlin_query(int(state.range(0)));
  std::size_t expanded = 0;
  for (auto _ : state) {
    std::vector<DistanceTable> tables;
    tables.reserve(q.size());
    expanded = 0;
    for (std::size_t i = 0; i < q.size(); ++i) {
      tables.emplace_back(moves, q.goals[i]);
      benchmark::DoNotOptimize(tables.back().at(q.starts[i]));
      expanded += tables.back().expanded();
    }
  }
  state.counters["cells_per_table"] = double(expanded) / double(q.size());
  state.counters["per_table"] = benchmark::Counter(
      double(state.iterations()) * double(q.size()),
      benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}
BENCHMARK(BM_TablesToStarts)->ArgName("agents")->Arg(100)->Unit(benchmark::kMillisecond);

// The same integer costs with std::priority_queue, for the ratio.
void BM_DistanceTableBinaryHeap(benchmark::State& state) {
  const GridMoves moves(berlin(), 8);
  const auto goals = berlin_goals();
  std::vector<std::uint32_t> dist;
  std::size_t k = 0;
  using Item = std::pair<std::uint32_t, taut::CellId>;
  for (auto _ : state) {
    dist.assign(moves.size(), 0xFFFFFFFFu);
    std::priority_queue<Item, std::vector<Item>, std::greater<>> open;
    const taut::CellId goal = goals[k++ % goals.size()];
    dist[goal] = 0;
    open.push({0, goal});
    while (!open.empty()) {
      const auto [d, c] = open.top();
      open.pop();
      if (d != dist[c]) continue;
      for (std::uint32_t mask = moves.mask(c) & ~1u; mask; mask &= mask - 1) {
        const int m = __builtin_ctz(mask);
        const taut::CellId v = moves.target(c, m);
        const std::uint32_t nd = d + (m >= 5 ? kDiagonalCost : kOrthogonalCost);
        if (nd < dist[v]) {
          dist[v] = nd;
          open.push({nd, v});
        }
      }
    }
    benchmark::DoNotOptimize(dist.data());
  }
}
BENCHMARK(BM_DistanceTableBinaryHeap)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
