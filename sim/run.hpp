#pragma once
// One whole run: fill (or cached settled bed), drive, record, account. The
// single entry point the app and the analysis use (a facade over sim/).
#include <functional>
#include <string>
#include <vector>

#include "sim/fill.hpp"
#include "sim/run_control.hpp"
#include "sim/run_file.hpp"
#include "sim/scene.hpp"
#include "sim/time_step.hpp"
#include "sim/warm_start.hpp"

namespace rheomap {

extern const char* const kVersion;

struct RunProgress {
  std::string stage;            // "settling" or "driving"
  double t_s = 0, t_end_s = 0;  // settling: simulated time; driving: since the drive started, of the run's (current) end
  double wall_s = 0;            // since the run started
  double stage_wall_s = 0;      // since this stage started
  double particle_steps_per_s = 0;
  // Settling: the bed's mean kinetic energy a sphere over m g d, the ratio that counts as rest, and
  // the time before which it does not count.
  double energy_ratio = 0, energy_ratio_at_rest = 0, rest_from_t_s = 0;
};

struct RunOptions {
  std::string out_dir;  // empty: nothing written (tests, benchmarks)
  FillOptions fill;
  std::function<void(const RunProgress&)> progress;
  double checkpoint_every_s = 60;  // wall time between checkpoints (out_dir/checkpoint.bin); 0: none
  bool resume = false;             // continue from out_dir/checkpoint.bin
  int threads = 1;                 // OpenMP threads (a resumed run keeps the count it started with)
  // Files of the folder's earlier run that a run in progress must not leave beside its own (the
  // app's summary.json): removed when the run starts writing.
  std::vector<std::string> stale_files;
  // A finished run keeps its final state in out_dir/checkpoint.bin (until its analysis is written);
  // resumed with recording_extension_cycles > 0, a finished run records that many cycles more.
  bool keep_final_checkpoint = false;
  int recording_extension_cycles = 0;
  // The CPU time of the run's earlier processes, where the caller knows it (a run resumed in the
  // process that drove it); -1: none before this one, or what the checkpoint resumed from says.
  double cpu_before_s = -1;
};

struct RunResult {
  std::string status = "ok";  // or "failed", with error
  std::string error;
  bool overlap_stopped = false;  // failed because an overlap passed numerics.max_overlap_over_d (stiffer contacts mend it)
  TimeStep time_step;
  FillInfo fill;
  WarmStart warm_start;  // run_file empty: the run started from the settled bed (or explicit spheres)
  std::string checkpoint_set_aside;  // a damaged checkpoint this run was to resume from, set aside (else empty)
  long steps = 0;        // driven steps
  std::size_t particles = 0;
  double wall_s = 0;        // whole run, settling included
  double drive_wall_s = 0;  // driven part
  // CPU time of the run's earlier processes (killed, then resumed from a checkpoint): this process's
  // own clock (sim/process_cpu.hpp) added to it is the run's CPU time so far.
  double cpu_before_s = 0;
  double particle_steps_per_s = 0;
  EnergyLedger totals;  // over the driven part
  StoredEnergy stored_start, stored_end;
  // A host's books (its own channels: sim/host.hpp): stored (kinetic + spring) at the drive's start
  // and end, and the residual of ΔE = drive work - dashpot - (work on the particles), over the
  // larger of the drive's work and the stored energy.
  HostMotion host_end;
  double host_stored_start_J = 0, host_stored_end_J = 0, host_balance_residual = 0;
  double max_kinetic_J = 0;
  double energy_balance_residual = 0;
  double max_running_residual = 0;      // the largest residual at any energy sample (the run stops beyond the scene's bound)
  double max_running_residual_t_s = 0;  // when
  double max_overlap_over_d = 0;
  double max_wall_overlap_over_d = 0;
  double max_pair_overlap_over_d = 0;
  double hertz_overlap_over_d = 0;  // Hertz for the scene's softer pairing at the fastest impact seen (any contact)
  double hertz_pair_overlap_over_d = 0, hertz_wall_overlap_over_d = 0;  // each kind at its own fastest impact
  double hertz_overlap_real_over_d = 0;
  double dissipated_per_cycle_J = 0;  // mean wall work per recorded cycle
  std::vector<CycleRecord> cycles;
  StopReason stop = StopReason::Running;  // why the drive ended (run_control)
  int judged_at_cycle = -1;               // cycles closed when run control stopped it (-1: it did not)
  std::vector<std::string> active;
  double total_mass_kg = 0;
  long frames = 0;
  int recorded_cycles = 0;  // the cycles the frames cover (more than drive.record_cycles where lengthened)
  long neighbour_list_builds = 0;
  int threads = 1;
};

RunResult run_scene(const Scene& s, const RunOptions& opt);

}  // namespace rheomap
