// Quality and speed of string_pull on real PiBT-8 plans: Berlin_1_256 with
// the first N agents of its random-20 scenario, radius 0.35. Both plugins are
// loaded from the build's plugin folder through the registry.
//
//   BM_Pibt8/N               PiBT-8 time (fresh generator: distance tables included)
//   BM_StringPull/N/mode     mode 1: safety-aware (first failure), 2: safety-aware
//                            (farthest), 0: plain pulling (critical regions off).
//                            Smoothing time; counters: reduction, length over the
//                            any-angle lower bound, intersections introduced
//                            (exact, continuous time), critical waypoints
//   BM_SmoothOverPibt/N      both stages in one iteration: smooth_ms / pibt_ms
//   BM_Exact/N/map/mode      exact mode (exact_puller.hpp) on map 0: Berlin_1_256
//                            random-20, 1: warehouse-20-40-10-2-1 random-3; mode 3:
//                            exact from the raw plan, 4: exact from the safety-aware
//                            pull, 5: exact from the refined plan (the generator of
//                            configs/exact_smooth_refined.toml), 1: the paper's
//                            safety-aware pull for comparison.
//                            Counters as above plus passes, shortcuts tried/accepted,
//                            smooth_over_pibt (against one PiBT-8 run on that instance)
//
// Run from anywhere:
//   build/bench/string_pull_bench --benchmark_repetitions=5 --benchmark_report_aggregates_only
#include <benchmark/benchmark.h>

#include <chrono>
#include <filesystem>
#include <map>
#include <memory>
#include <tuple>

#include "taut/core/any_angle_bound.hpp"
#include "taut/io/instance.hpp"
#include "taut/io/movingai.hpp"
#include "taut/plugin/configuration_generator.hpp"
#include "taut/plugin/smoother.hpp"
#include "taut/runtime/registry.hpp"

namespace {

using Clock = std::chrono::steady_clock;
constexpr double kRadius = 0.35;

double ms_since(Clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
}

struct World {
  taut::Registry registry;
  taut::Grid grid;
  taut::Scenario scenario;
  std::string error;

  World(const std::string& map, const std::string& scen) {
    const std::string dir = TAUT_PLUGIN_DIR;
    for (const char* m : {"/taut_pibt8.so", "/taut_string_pull.so"})
      if (!registry.load(dir + m)) error += std::string(m + 1) + " could not be loaded; ";
    grid = taut::read_movingai_map(std::string(TAUT_SOURCE_DIR) + "/maps/" + map);
    scenario = taut::read_scenario(std::string(TAUT_SOURCE_DIR) + "/maps/" + scen);
  }
};

// 0: Berlin_1_256 random-20, 1: warehouse-20-40-10-2-1 random-3.
World& world(int map = 0) {
  static World berlin("Berlin_1_256.map", "Berlin_1_256-random-20.scen");
  static World warehouse("warehouse-20-40-10-2-1.map", "warehouse-20-40-10-2-1-random-3.scen");
  return map == 0 ? berlin : warehouse;
}

struct Instance {
  taut::Query query;
  taut::DiscretePlan raw;
  double lower_bound = 0.0;
  double pibt_ms = 0.0;  // one fresh PiBT-8 run, distance tables included
  bool ok = false;
};

// PiBT-8 as configs/default.toml has it, or (refined) as
// configs/exact_smooth_refined.toml: LaCAM, then 1,000 refiner groups of up to
// 64 agents, straight candidates.
std::shared_ptr<taut::ConfigurationGenerator> make_pibt(bool refined = false) {
  auto g = world().registry.create<taut::ConfigurationGenerator>("pibt8");
  (void)g->configure(refined ? taut::Params::from_toml(
                                   "candidate_order = \"straight\"\nsearch = \"lacam\"\nrefine = true\n"
                                   "refine_group = 64\nrefine_iterations = 1000\nanytime_seconds = 0.0")
                             : taut::Params());
  return g;
}

// Modes: 0 plain, 1 safety-aware (first failure), 2 safety-aware (farthest),
// 3 exact from the raw plan, 4 exact from the safety-aware pull (BM_Exact's
// mode 5 is mode 3 on the refined plan).
std::shared_ptr<taut::Smoother> make_smoother(int mode, bool stats) {
  auto s = world().registry.create<taut::Smoother>("string_pull");
  std::string toml = std::string("critical_regions = ") + (mode != 0 ? "true" : "false") + "\n";
  toml += std::string("pull = ") + (mode == 2 ? "\"farthest\"" : "\"first_failure\"") + "\n";
  if (mode >= 3) toml += std::string("exact = true\nstart = ") + (mode == 3 ? "\"raw\"" : "\"safety_aware\"") + "\n";
  toml += std::string("count_intersections = ") + (stats ? "true" : "false") + "\n";
  (void)s->configure(taut::Params::from_toml(toml));
  return s;
}

// The PiBT-8 plan (or the refined one) for the first n agents of a map's
// scenario, planned once.
const Instance& instance(int n, int map = 0, bool refined = false) {
  static std::map<std::tuple<int, int, bool>, Instance> cache;
  auto it = cache.find({n, map, refined});
  if (it != cache.end()) return it->second;
  Instance& in = cache[{n, map, refined}];
  World& w = world(map);
  in.query = taut::query_from_scenario(w.grid, w.scenario, n, kRadius);
  taut::Stats stats;
  const auto t0 = Clock::now();
  const taut::Status st =
      make_pibt(refined)->generate({w.grid, in.query}, in.raw, taut::Deadline::never(), stats);
  in.pibt_ms = ms_since(t0);
  in.ok = st.ok() && in.raw.reached_goals;
  in.lower_bound = taut::AnyAngleBound(w.grid).sum(in.query);
  return in;
}

bool ready(benchmark::State& state) {
  if (!world().error.empty()) {
    state.SkipWithError(world().error.c_str());
    return false;
  }
  return true;
}

void BM_Pibt8(benchmark::State& state) {
  if (!ready(state)) return;
  World& w = world();
  const taut::Query q = taut::query_from_scenario(w.grid, w.scenario, int(state.range(0)), kRadius);
  for (auto _ : state) {
    auto gen = make_pibt();
    taut::DiscretePlan plan;
    taut::Stats stats;
    benchmark::DoNotOptimize(gen->generate({w.grid, q}, plan, taut::Deadline::never(), stats));
    state.counters["steps"] = plan.steps();
  }
}

void BM_StringPull(benchmark::State& state) {
  if (!ready(state)) return;
  const int mode = int(state.range(1));
  const Instance& in = instance(int(state.range(0)));
  if (!in.ok) {
    state.SkipWithError("PiBT-8 did not reach every goal");
    return;
  }
  const taut::Grid& g = world().grid;
  auto smoother = make_smoother(mode, false);
  for (auto _ : state) {
    auto trajectories = taut::to_trajectories(g, in.raw);
    taut::Stats stats;
    benchmark::DoNotOptimize(smoother->smooth({g, in.query}, in.raw, trajectories, stats, taut::Deadline::never()));
  }
  // Quality, once, outside the timed loop.
  auto trajectories = taut::to_trajectories(g, in.raw);
  taut::Stats stats;
  (void)make_smoother(mode, true)->smooth({g, in.query}, in.raw, trajectories, stats, taut::Deadline::never());
  state.counters["reduction"] = stats["reduction"];
  state.counters["len_over_lb"] = stats["length"] / in.lower_bound;
  state.counters["raw_over_lb"] = stats["raw_length"] / in.lower_bound;
  state.counters["intersections"] = stats["intersections_introduced"];
  if (mode != 0) state.counters["critical_wp"] = stats["critical_waypoints"];
}

void BM_SmoothOverPibt(benchmark::State& state) {
  if (!ready(state)) return;
  World& w = world();
  const taut::Query q = taut::query_from_scenario(w.grid, w.scenario, int(state.range(0)), kRadius);
  auto smoother = make_smoother(1, false);
  double pibt_ms = 0.0, smooth_ms = 0.0;
  for (auto _ : state) {
    auto gen = make_pibt();
    taut::DiscretePlan plan;
    taut::Stats stats;
    auto t0 = Clock::now();
    (void)gen->generate({w.grid, q}, plan, taut::Deadline::never(), stats);
    pibt_ms += ms_since(t0);
    auto trajectories = taut::to_trajectories(w.grid, plan);
    t0 = Clock::now();
    (void)smoother->smooth({w.grid, q}, plan, trajectories, stats, taut::Deadline::never());
    smooth_ms += ms_since(t0);
  }
  state.counters["pibt_ms"] = benchmark::Counter(pibt_ms, benchmark::Counter::kAvgIterations);
  state.counters["smooth_ms"] = benchmark::Counter(smooth_ms, benchmark::Counter::kAvgIterations);
  state.counters["smooth_over_pibt"] = pibt_ms > 0.0 ? smooth_ms / pibt_ms : 0.0;
}

void BM_Exact(benchmark::State& state) {
  if (!ready(state)) return;
  const int map = int(state.range(1)), mode = int(state.range(2)) == 5 ? 3 : int(state.range(2));
  const Instance& in = instance(int(state.range(0)), map, state.range(2) == 5);
  if (!in.ok) {
    state.SkipWithError("PiBT-8 did not reach every goal");
    return;
  }
  const taut::Grid& g = world(map).grid;
  auto smoother = make_smoother(mode, false);
  taut::Stats stats;
  double ms = 0.0;
  for (auto _ : state) {
    auto trajectories = taut::to_trajectories(g, in.raw);
    stats.clear();
    const auto t0 = Clock::now();
    benchmark::DoNotOptimize(smoother->smooth({g, in.query}, in.raw, trajectories, stats, taut::Deadline::never()));
    ms += ms_since(t0);
  }
  auto trajectories = taut::to_trajectories(g, in.raw);
  taut::Stats q;
  (void)make_smoother(mode, true)->smooth({g, in.query}, in.raw, trajectories, q, taut::Deadline::never());
  state.counters["len_over_lb"] = q["length"] / in.lower_bound;
  state.counters["raw_over_lb"] = q["raw_length"] / in.lower_bound;
  state.counters["intersections"] = q["intersections_introduced"];
  state.counters["smooth_over_pibt"] = ms / double(state.iterations()) / in.pibt_ms;
  state.counters["pibt_ms"] = in.pibt_ms;
  if (mode >= 3) {
    state.counters["passes"] = q["passes"];
    state.counters["tried"] = q["shortcuts_tried"];
    state.counters["accepted"] = q["shortcuts_accepted"];
  }
}

void BM_LowerBound(benchmark::State& state) {
  if (!ready(state)) return;
  World& w = world();
  const taut::Query q = taut::query_from_scenario(w.grid, w.scenario, int(state.range(0)), kRadius);
  for (auto _ : state) benchmark::DoNotOptimize(taut::AnyAngleBound(w.grid).sum(q));
}

}  // namespace

BENCHMARK(BM_Pibt8)->Arg(100)->Arg(1000)->Unit(benchmark::kMillisecond)->Iterations(3);
BENCHMARK(BM_StringPull)
    ->ArgsProduct({{50, 100, 200, 500, 1000}, {1, 2, 0}})
    ->ArgNames({"agents", "mode"})
    ->Unit(benchmark::kMillisecond);
BENCHMARK(BM_SmoothOverPibt)->Arg(1000)->Unit(benchmark::kMillisecond)->Iterations(3);
BENCHMARK(BM_Exact)
    ->ArgsProduct({{100, 500, 1000}, {0}, {1, 3, 4, 5}})
    ->ArgNames({"agents", "map", "mode"})
    ->Unit(benchmark::kMillisecond)
    ->Iterations(1);
BENCHMARK(BM_Exact)
    ->ArgsProduct({{100, 300}, {1}, {1, 3, 4, 5}})
    ->ArgNames({"agents", "map", "mode"})
    ->Unit(benchmark::kMillisecond)
    ->Iterations(1);
BENCHMARK(BM_LowerBound)->Arg(1000)->Unit(benchmark::kMillisecond)->Iterations(3);

BENCHMARK_MAIN();
