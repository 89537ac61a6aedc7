#pragma once
// The books of each drive cycle: its wall work and dissipation by channel (the ledger's change over
// the cycle) and its largest overlaps, which are per-cycle maxima in the ledger.
#include "sim/drive_loop.hpp"
#include "sim/run.hpp"
#include "sim/run_file.hpp"
#include "sim/system.hpp"

namespace rheomap {

// Closes the cycle that ends at this step and opens the next (weight_N: the bed's, for the floor's
// force over it).
void close_cycle(System& sys, const DriveSchedule& d, double weight_N, DriveLoop& loop, RunResult& r, RunFileWriter* file);

// The mean wall work of the recorded cycles: the dissipation per cycle the summary reports.
double mean_recorded_wall_work_J(const std::vector<CycleRecord>& cycles, int recorded_cycles);

}  // namespace rheomap
