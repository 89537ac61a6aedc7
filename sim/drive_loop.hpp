#pragma once
// The drive's timetable and where the drive loop stands: what the run loop's parts share and what a
// checkpoint saves.
#include <algorithm>
#include <cmath>
#include <vector>

#include "sim/energy_ledger.hpp"
#include "sim/harmonic_fit.hpp"
#include "sim/run_control.hpp"
#include "sim/run_file.hpp"
#include "sim/scene.hpp"

namespace rheomap {

// When things happen, in steps of dt from the drive's start.
struct DriveSchedule {
  double dt = 0, period = 0;
  long n_steps = 0;
  double t_start = 0;       // the drive starts at top dead centre (see make_schedule)
  double record_start = 0;  // the first recorded cycle's start
  long frames_total = 0;

  long step_at(double t) const { return std::lround((t - t_start) / dt); }
};

// The drive starts at top dead centre (z = A, velocity 0) with the bed lifted by A: switching it on
// is then a jump in acceleration, not a velocity shock into the resting bed.
// A run of `cycles` cycles (drive.cycles, or fewer where run control stopped it), the last
// drive.record_cycles of them recorded.
inline DriveSchedule make_schedule(const Scene& s, double dt, int cycles) {
  DriveSchedule d;
  d.dt = dt;
  d.period = 1.0 / s.drive.frequency_hz;
  d.n_steps = std::max(1L, std::lround(cycles * d.period / dt));
  d.t_start = s.drive.driven() ? 0.25 * d.period : 0.0;
  const int recorded = std::min(s.drive.record_cycles, cycles);
  d.record_start = d.t_start + (cycles - recorded) * d.period;
  d.frames_total = static_cast<long>(recorded) * s.recording.frames_per_cycle;
  return d;
}

// Where the drive loop stands: its counters and what it has recorded so far.
struct DriveLoop {
  long step = 0;  // the next step to take
  long next_sample = 0, sample_index = 0;
  long frame_index = 1, next_frame = -1;
  int cycle = 0;
  long next_cycle = 0;
  EnergyLedger at_cycle_start;
  // The floor's force on the bed, each energy sample's mean: the last sample's time and impulse, and
  // the smallest mean force of the cycle so far (+inf before its first).
  double floor_sample_t_s = 0, floor_sample_impulse_Ns = 0;
  bool floor_sampled = false;
  double min_floor_force_N = INFINITY;
  HarmonicFit host_fit;  // a host's motion over the cycle so far (its energy samples)
  // When the run ends (cycles driven in all: drive.cycles until run control stops it sooner) and why.
  int end_cycle = 0;
  StopReason stop = StopReason::Running;
  int judged_at_cycle = -1;  // the cycles closed when run control stopped it
  std::vector<double> frame_times;
  RunFileRows rows;                     // run.h5's rows at this point
  double wall_s = 0, drive_wall_s = 0;  // spent up to this point
  double cpu_s = 0;                     // CPU time up to this point, over every process of the run (killed, resumed)
};

// The timetable of a run resumed where `loop` stands, ending at loop.end_cycle. Once frames are
// recorded, the recording starts where they did: a recording lengthened after the run (rolls
// suspected, app/run_command.cpp) holds more cycles than drive.record_cycles.
inline DriveSchedule resumed_schedule(const Scene& s, double dt, const DriveLoop& loop) {
  DriveSchedule d = make_schedule(s, dt, loop.end_cycle);
  if (loop.frame_times.empty()) return d;
  const int fpc = s.recording.frames_per_cycle;
  // The first frame closes the first recorded cycle's first 1/fpc (to a step).
  const long first_cycle = std::lround((loop.frame_times.front() - d.t_start) / d.period - 1.0 / fpc);
  d.record_start = d.t_start + first_cycle * d.period;
  d.frames_total = static_cast<long>(loop.end_cycle - first_cycle) * fpc;
  return d;
}

}  // namespace rheomap
