// Instructions per particle-step of the core, counted by callgrind (repeatable on a noisy
// machine): the warm-up runs uninstrumented, then N steps are counted.
//   valgrind --tool=callgrind --instr-atstart=no build/bench/core_instructions [N]
#include <valgrind/callgrind.h>

#include <cstdio>
#include <cstdlib>

#include "paper_bed.hpp"

int main(int argc, char** argv) {
  const long steps = argc > 1 ? std::atol(argv[1]) : 2000;
  rheomap::System sys = rheomap::vibrating_paper_bed({});
  CALLGRIND_START_INSTRUMENTATION;
  CALLGRIND_ZERO_STATS;
  for (long k = 0; k < steps; ++k) sys.step();
  CALLGRIND_STOP_INSTRUMENTATION;
  std::printf("%ld steps x %zu particles = %.6g particle-steps\n", steps, sys.p.n,
              static_cast<double>(steps) * static_cast<double>(sys.p.n));
  return 0;
}
