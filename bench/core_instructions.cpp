// Instructions per particle-step of the core, counted by callgrind (repeatable on a noisy
// machine): the warm-up runs uninstrumented, then N steps are counted.
//   valgrind --tool=callgrind --instr-atstart=no build/bench/core_instructions [N [WARM_UP_CYCLES [KEY=VALUE ...]]]
// Defaults: 2000 steps after 2 cycles of the paper drive (A = 2 mm, f = 30 Hz: a bed in flight
// most of the cycle). A dense bed, every sphere in contact: 2000 0 drive.amplitude_m=0.0005 drive.frequency_hz=15
#include <valgrind/callgrind.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "bench/paper_bed.hpp"

int main(int argc, char** argv) {
  const long steps = argc > 1 ? std::atol(argv[1]) : 2000;
  const double warm_up = argc > 2 ? std::atof(argv[2]) : 2;
  const std::vector<std::string> sets(argv + std::min(argc, 3), argv + argc);
  rheomap::System sys = rheomap::vibrating_paper_bed(sets, warm_up);
  CALLGRIND_START_INSTRUMENTATION;
  CALLGRIND_ZERO_STATS;
  for (long k = 0; k < steps; ++k) sys.step();
  CALLGRIND_STOP_INSTRUMENTATION;
  std::printf("%ld steps x %zu particles = %.6g particle-steps\n", steps, sys.p.n,
              static_cast<double>(steps) * static_cast<double>(sys.p.n));
  return 0;
}
