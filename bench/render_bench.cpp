// Frames per second for 2000 spheres at 1280x720 (EGL on llvmpipe): drawing alone, into PNG
// files, and into an H.264 MP4 (ffmpeg encoding in a second process).
#include <cmath>
#include <filesystem>

#include <benchmark/benchmark.h>

#include "render/movie.hpp"
#include "render/snapshot.hpp"

namespace {
using namespace rheomap::render;

struct Bed {
  std::vector<float> x, z, r, v;
  void shake(int frame) {  // 2000 spheres on a loose lattice, moving a little each frame
    x.clear(), z.clear(), r.clear(), v.clear();
    for (int i = 0; i < 50; ++i)
      for (int k = 0; k < 40; ++k) {
        const float phase = 0.3f * frame + 0.7f * i + 1.3f * k;
        x.push_back(0.001f + 0.00196f * i + 0.0002f * std::sin(phase));
        z.push_back(0.001f + 0.0011f * k + 0.0002f * std::cos(phase));
        r.push_back(0.001f);
        v.push_back(0.5f + 0.5f * std::sin(phase));
      }
  }
};

template <class Sink>
void frames(benchmark::State& state, Sink&& sink) {
  HeadlessContext ctx(GlBackend::Egl, 1280, 720);
  SnapshotStyle st;
  st.quantity = "speed [m/s]";
  SnapshotRenderer r(ctx, st);
  Bed bed;
  int f = 0;
  for (auto _ : state) {
    bed.shake(f++);
    sink(r.draw(bed.x, bed.z, bed.r, bed.v, 0.0, "benchmark"));
  }
  state.counters["frames_per_s"] = benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}

void BM_DrawOnly(benchmark::State& s) {
  frames(s, [](const Image&) {});
}
void BM_DrawToPng(benchmark::State& s) {
  const auto path = (std::filesystem::temp_directory_path() / "rheomap_bench.png").string();
  frames(s, [&](const Image& img) { write_png(img, path); });
}
void BM_DrawToMp4(benchmark::State& s) {
  const auto path = (std::filesystem::temp_directory_path() / "rheomap_bench.mp4").string();
  MovieWriter movie(path, 1280, 720, 25);
  frames(s, [&](const Image& img) { movie.add(img); });
  movie.close();  // the encoder's tail is part of the cost
}
BENCHMARK(BM_DrawOnly)->Unit(benchmark::kMillisecond)->MinTime(3.0)->UseRealTime();
BENCHMARK(BM_DrawToPng)->Unit(benchmark::kMillisecond)->MinTime(3.0)->UseRealTime();
BENCHMARK(BM_DrawToMp4)->Unit(benchmark::kMillisecond)->MinTime(3.0)->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
