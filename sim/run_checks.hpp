#pragma once
// The end-of-run checks that the summary reports: the ledger's balance over the whole drive, the
// largest overlaps, and Hertz's overlaps at the fastest impacts seen (scaled and real moduli).
#include "sim/run.hpp"
#include "sim/system.hpp"

namespace rheomap {

// Fills r's totals, maxima, residual, frames, dissipation per cycle and Hertz overlaps.
void finish_result(const Scene& s, const System& sys, double lift_one_diameter_J, long frames, RunResult& r);

}  // namespace rheomap
