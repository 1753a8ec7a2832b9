// The SIPP resolver inside the paper's pipeline (configs/default.toml:
// pibt8 + string_pull + sipp), on Berlin_1_256 random-20 and
// warehouse-20-40-10-2-1 random-3 at 100, 500 and 1,000 agents. Each
// iteration runs the whole pipeline once; counters give the conflicts
// smoothing introduced, how many SIPP fixed and how many fell back to raw
// moves, what is left (must be 0), and the resolver's share of the pipeline
// time. The "naive" variant smooths without critical regions, which
// introduces far more conflicts, to load the resolver.
//   build/bench/sipp_resolver_bench --benchmark_repetitions=5 \
//       --benchmark_report_aggregates_only=true     (from the source root)
#include <benchmark/benchmark.h>

#include <fstream>
#include <sstream>

#include "taut/io/instance.hpp"
#include "taut/io/movingai.hpp"
#include "taut/runtime/pipeline.hpp"
#include "taut/runtime/registry.hpp"

namespace {

struct Instance {
  const char* map;
  const char* scen;
};
const Instance kBerlin{"maps/Berlin_1_256.map", "maps/Berlin_1_256-random-20.scen"};
const Instance kWarehouse{"maps/warehouse-20-40-10-2-1.map",
                          "maps/warehouse-20-40-10-2-1-random-3.scen"};

std::string read_text(const std::string& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

void run(benchmark::State& state, const Instance& inst, bool naive) {
  taut::Registry registry;
  registry.add_search_path(TAUT_PLUGIN_DIR);
  registry.scan();
  if (!registry.has("pibt8") || !registry.has("string_pull") || !registry.has("sipp")) {
    state.SkipWithError("needs the pibt8, string_pull and sipp plugins");
    return;
  }
  std::string config = read_text("configs/default.toml");
  if (naive) {
    const std::string key = "critical_regions = true";
    config.replace(config.find(key), key.size(), "critical_regions = false");
  }
  config.replace(config.find("time_limit = 60.0"), 17, "time_limit = 600.0");
  auto pipeline = taut::Pipeline::from_string(config, "configs/default.toml", registry);
  const taut::Grid grid = taut::read_movingai_map(inst.map);
  const int agents = static_cast<int>(state.range(0));
  const taut::Query query = taut::query_from_scenario(grid, taut::read_scenario(inst.scen), agents, 0.35);
  double found = 0, sipp = 0, reverted = 0, remaining = 0, resolver_ms = 0, total_ms = 0, solved = 0;
  double search_ms = 0, validations = 0;
  for (auto _ : state) {
    const taut::PipelineResult r = pipeline.run(grid, query, taut::Deadline::never());
    found += r.stats.count("conflicts_found") ? r.stats.at("conflicts_found") : 0;
    sipp += r.stats.count("resolved_by_sipp") ? r.stats.at("resolved_by_sipp") : 0;
    reverted += r.stats.count("reverted") ? r.stats.at("reverted") : 0;
    remaining += r.stats.count("conflicts_remaining") ? r.stats.at("conflicts_remaining") : 0;
    remaining += static_cast<double>(r.validation.conflicts.size());
    search_ms += r.stats.count("sipp_search_ms") ? r.stats.at("sipp_search_ms") : 0;
    validations += r.stats.count("sipp_validations") ? r.stats.at("sipp_validations") : 0;
    for (const auto& t : r.timings)
      if (t.stage == "resolver") resolver_ms += t.ms;
    total_ms += r.total_ms;
    solved += r.solved ? 1 : 0;
  }
  const double n = static_cast<double>(state.iterations());
  state.counters["conflicts_found"] = found / n;
  state.counters["fixed_by_sipp"] = sipp / n;
  state.counters["reverted"] = reverted / n;
  state.counters["remaining"] = remaining / n;
  state.counters["sipp_share_pct"] = sipp + reverted > 0 ? 100.0 * sipp / (sipp + reverted) : 100.0;
  state.counters["resolver_ms"] = resolver_ms / n;
  state.counters["pipeline_ms"] = total_ms / n;
  state.counters["resolver_pct"] = 100.0 * resolver_ms / total_ms;
  state.counters["solved"] = solved / n;
  state.counters["search_ms"] = search_ms / n;
  state.counters["validations"] = validations / n;
}

void BM_Berlin(benchmark::State& s) { run(s, kBerlin, false); }
void BM_Warehouse(benchmark::State& s) { run(s, kWarehouse, false); }
void BM_BerlinNaive(benchmark::State& s) { run(s, kBerlin, true); }
void BM_WarehouseNaive(benchmark::State& s) { run(s, kWarehouse, true); }

#define TAUT_AGENTS ->Arg(100)->Arg(500)->Arg(1000)->Unit(benchmark::kMillisecond)->Iterations(1)
BENCHMARK(BM_Berlin) TAUT_AGENTS;
BENCHMARK(BM_Warehouse) TAUT_AGENTS;
BENCHMARK(BM_BerlinNaive) TAUT_AGENTS;
BENCHMARK(BM_WarehouseNaive) TAUT_AGENTS;

}  // namespace

BENCHMARK_MAIN();
