#pragma once
// The run's watch on its own validity, at every step (the overlap bound) and at every energy sample
// (the ledger's balance, NaN, a sphere outside the box): a non-empty message stops the run.
#include <string>

#include "sim/drive_loop.hpp"
#include "sim/energy_ledger.hpp"
#include "sim/run.hpp"
#include "sim/run_file.hpp"
#include "sim/system.hpp"

namespace rheomap {

// An overlap beyond numerics.max_overlap_over_d: the contacts are too soft for the drive.
std::string overlap_failure(const Scene& s, const System& sys);

struct EnergyWatch {
  // The ledger's scale is at least the work of lifting the bed by a diameter: a bed at rest or
  // riding the floor has little net wall work or kinetic energy to compare with.
  double lift_one_diameter_J = 0;

  // Books the stored energy (into r and the file), schedules the next sample, and says why the run
  // must stop, if it must.
  std::string sample(const Scene& s, const System& sys, const DriveSchedule& d, long step, DriveLoop& loop, RunResult& r,
                     RunFileWriter* file) const;
};

// |dE_stored - W_walls + D - W_stiffening| over the larger of |W_walls| and scale_J.
double balance_residual(const StoredEnergy& start, const StoredEnergy& end, const EnergyLedger& L, double scale_J);

}  // namespace rheomap
