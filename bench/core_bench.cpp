// Particle-steps per second of the core on the paper scene in vibration (A = 2 mm, f = 30 Hz),
// one thread, from the settled bed (settled once and cached).
#include <benchmark/benchmark.h>

#include "bench/paper_bed.hpp"

namespace {
using namespace rheomap;

void BM_PaperSceneVibrated(benchmark::State& state) {
  System sys = vibrating_paper_bed({});
  for (auto _ : state) sys.step();
  state.counters["particle_steps_per_s"] =
      benchmark::Counter(static_cast<double>(state.iterations() * sys.p.n), benchmark::Counter::kIsRate);
  state.counters["dt_s"] = sys.dt_s;
}
BENCHMARK(BM_PaperSceneVibrated)->Unit(benchmark::kMicrosecond)->MinTime(5.0);

}  // namespace

BENCHMARK_MAIN();
