// One big run on one core against all of them, from the same state: the paper's settled bed laid
// COPIES times side by side (2000 spheres each) in a box as many times longer, driven WARM_UP
// cycles (A = 2 mm, f = 30 Hz) on every core, then STEPS steps timed from that state on 1 thread
// and on all, REPEATS times each, alternating (this machine is noisy: the best of each counts).
//   build/bench/big_bed [COPIES [STEPS [WARM_UP_CYCLES [REPEATS]]]]     (defaults 50, 1000, 1, 3)
#include <omp.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <vector>

#include "bench/paper_bed.hpp"

int main(int argc, char** argv) {
  const int copies = argc > 1 ? std::atoi(argv[1]) : 50;
  const long steps = argc > 2 ? std::atol(argv[2]) : 1000;
  const double warm_up = argc > 3 ? std::atof(argv[3]) : 1;
  const int repeats = argc > 4 ? std::atoi(argv[4]) : 3;
  const int cores = omp_get_num_procs();
  rheomap::System start = rheomap::tiled_paper_bed(copies, {});
  start.threads = cores;
  while (start.t_s < warm_up / start.box.frequency_hz) start.step();
  double best[2] = {0, 0};
  const int counts[2] = {1, cores};
  std::vector<rheomap::System> last(2);
  for (int r = 0; r < repeats; ++r)
    for (int k = 0; k < 2; ++k) {
      rheomap::System& sys = last[k] = start;
      sys.threads = counts[k];
      sys.step();  // the first step may rebuild the list and re-split the ranges for this count
      const auto t0 = std::chrono::steady_clock::now();
      for (long s = 0; s < steps; ++s) sys.step();
      const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      const double rate = static_cast<double>(steps) * static_cast<double>(sys.p.n) / wall;
      best[k] = std::max(best[k], rate);
      std::printf("%zu spheres, %d thread(s): %.3e particle-steps/s\n", sys.p.n, counts[k], rate);
    }
  // The same steps on 1 thread and on all give the same bed up to round-off (by sphere id: slots move).
  std::vector<double> x1(start.p.n), y1(start.p.n), z1(start.p.n);
  for (std::size_t k = 0; k < last[0].p.n; ++k) {
    const int id = last[0].p.id[k];
    x1[id] = last[0].p.x[k], y1[id] = last[0].p.y[k], z1[id] = last[0].p.z[k];
  }
  double max_dx = 0;
  for (std::size_t k = 0; k < last[1].p.n; ++k) {
    const int id = last[1].p.id[k];
    max_dx = std::max(
        {max_dx, std::fabs(last[1].p.x[k] - x1[id]), std::fabs(last[1].p.y[k] - y1[id]), std::fabs(last[1].p.z[k] - z1[id])});
  }
  std::printf("largest difference in position, 1 thread against %d, after %ld steps: %.2e d\n", cores, steps + 1,
              max_dx / start.p.radius[0] / 2);
  std::printf("best: 1 thread %.3e, %d threads %.3e particle-steps/s: speed-up %.2f, efficiency %.0f %%\n", best[0], cores,
              best[1], best[1] / best[0], 100 * best[1] / best[0] / cores);
  return 0;
}
