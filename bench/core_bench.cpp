// Particle-steps per second of the core on the paper scene in vibration (A = 2 mm, f = 30 Hz),
// one thread, from the settled bed (settled once and cached).
#include <benchmark/benchmark.h>

#include <filesystem>

#include "fill.hpp"
#include "setup.hpp"
#include "time_step.hpp"

#ifndef RHEOMAP_SOURCE_DIR
#define RHEOMAP_SOURCE_DIR "."
#endif

namespace {
using namespace rheomap;

System vibrating_paper_bed(const std::vector<std::string>& sets) {
  const Scene s = load_scene_file(std::string(RHEOMAP_SOURCE_DIR) + "/gallery/scenes/paper.toml", sets);
  FillOptions fo;
  fo.cache_dir = default_cache_dir();
  FillInfo info;
  const auto spheres = initial_spheres(s, fo, info);
  System sys = make_system(s, spheres, choose_time_step(s, drive_impact_speed_m_s(s)).dt_s);
  sys.box.amplitude_m = s.amplitude_m;
  sys.box.frequency_hz = s.frequency_hz;
  // Into steady vibration first: two drive cycles.
  while (sys.t_s < 2.0 / s.frequency_hz) sys.step();
  return sys;
}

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
