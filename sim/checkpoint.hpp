#pragma once
// A run's whole state between two steps, written now and then while it drives, so that
// `rheomap run --resume DIR` continues bit for bit where a killed run stopped.
#include <string>
#include <vector>

#include "run.hpp"
#include "run_file.hpp"
#include "scene.hpp"
#include "system.hpp"

namespace rheomap {

// Where the drive loop stands: its counters and what it has recorded so far.
struct DriveLoop {
  long step = 0;  // the next step to take
  long next_sample = 0, sample_index = 0;
  long frame_index = 1, next_frame = -1;
  int cycle = 0;
  long next_cycle = 0;
  EnergyLedger at_cycle_start;
  std::vector<double> frame_times;
  RunFileRows rows;                     // run.h5's rows at this point
  double wall_s = 0, drive_wall_s = 0;  // spent up to this point
};

// Written aside and renamed into place: a kill while writing leaves the previous checkpoint.
void write_checkpoint(const std::string& path, const Scene& s, const System& sys, const DriveLoop& loop,
                      const RunResult& r);
// The System (from make_system for the scene, then the saved state), the loop and the result so far.
// Throws CheckpointError naming the file when it is missing, cut short, or another scene's or version's.
System read_checkpoint(const std::string& path, const Scene& s, double dt_s, DriveLoop& loop, RunResult& r);

struct CheckpointError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

}  // namespace rheomap
