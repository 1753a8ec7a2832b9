// Slicing maps/geb079.bt (FR-079 corridor, 8 cm voxels, 428k leaves) in the
// 0.1-1.8 m band, and, separately, loading the file. Run from anywhere:
//   build/bench/octomap_slice_bench
#include <benchmark/benchmark.h>

#include "octree_file.hpp"
#include "octree_slicer.hpp"

namespace {

using namespace taut::octomap_slice;

const char* kGeb079 = TAUT_SOURCE_DIR "/maps/geb079.bt";

void BM_LoadGeb079(benchmark::State& state) {
  for (auto _ : state) {
    OctreeFile f = load_octree(kGeb079);
    benchmark::DoNotOptimize(f.tree.get());
  }
}

void BM_SliceGeb079(benchmark::State& state) {
  const OctreeFile f = load_octree(kGeb079);
  SliceOptions o;
  o.z_min = 0.1;
  o.z_max = 1.8;
  o.cell_voxels = static_cast<int>(state.range(0));
  o.inflate = static_cast<double>(state.range(1)) / 100.0;
  std::size_t occupied = 0;
  for (auto _ : state) {
    Slice s = slice_octree(f, o);
    occupied = s.counts.occupied;
    benchmark::DoNotOptimize(s.grid);
  }
  state.counters["occupied_cells"] = static_cast<double>(occupied);
}

BENCHMARK(BM_LoadGeb079)->Unit(benchmark::kMillisecond)->Repetitions(5)->ReportAggregatesOnly(true);
BENCHMARK(BM_SliceGeb079)
    ->ArgNames({"cell_voxels", "inflate_cm"})
    ->Args({1, 0})
    ->Args({2, 0})
    ->Args({1, 30})
    ->Unit(benchmark::kMillisecond)
    ->Repetitions(9)
    ->ReportAggregatesOnly(true);

}  // namespace

BENCHMARK_MAIN();
