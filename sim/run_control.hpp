#pragma once
// Run control (docs/design.md section 4): psi of the per-cycle wall-work series over its stationary
// window with a 95 % interval, and the rule that says at a cycle's close whether a driven run may stop:
// psi known to max(tolerance |psi|, psi_floor), or a bed resting on the floor.
#include <optional>
#include <string>
#include <vector>

#include "sim/cycle_statistics.hpp"
#include "sim/run_file.hpp"
#include "sim/scene.hpp"

namespace rheomap {

// Why a run stopped: "fixed" (a fixed-length run), "converged", "solid" (resting bed, psi a bound),
// "maximum" (drive.cycles reached unconverged), "failed" (the run stopped on an error); "running"
// before.
enum class StopReason { Running, Fixed, Converged, Solid, Maximum, Failed };
const char* stop_reason_name(StopReason r);

// The wall work per cycle as a series: where it becomes stationary (MSER-5), the motion's period,
// the mean's 95 % interval by batch means over whole periods from there on, and whether it holds two
// levels (sim/cycle_statistics.hpp).
struct CycleSeries {
  int cycles = 0;                 // driven cycles in the series
  int stationary_from_cycle = 0;  // the warm-up cut
  bool stationary = false;
  bool stationarity_judged = false;  // fewer than 10 cycles: too short to say
  int period_cycles = 1;
  MeanInterval wall_work_J;                   // over the stationary window
  std::optional<double> psi, psi_half_width;  // the same over E_ref (no drive: none)
  Levels levels;
};
CycleSeries cycle_series(const std::vector<double>& wall_work_J, double reference_energy_J);

// A resting bed: the floor never let go of it (its force, averaged over an energy sample, stayed above
// kFlightForceOverWeight of the weight: below it the bed counts as in flight, here and in the phase
// label's flight fraction) and every cycle dissipated less than psi_floor E_ref, over the
// last kRestingCycles cycles. Its psi is then reported as the bound psi_floor.
inline constexpr int kRestingCycles = 8;
inline constexpr double kFlightForceOverWeight = 0.05;
bool resting_bed(const std::vector<CycleRecord>& cycles, double reference_energy_J, double psi_floor);

// The half-width psi must reach: max(tolerance |psi|, psi_floor).
double psi_tolerance(const RunControlSpec& rc, double psi);

// psi is known: the series is judged stationary, holds at least min_stationary_cycles cycles after the
// cut, has one level, and its half-width is within psi_tolerance.
bool psi_converged(const CycleSeries& c, const RunControlSpec& rc);

// At a cycle's close, over all cycles so far: Converged, Solid, or Running (go on).
StopReason judge_stop(const std::vector<CycleRecord>& cycles, double reference_energy_J, const RunControlSpec& rc);

// A host's run is judged on what it is run for, the host's amplitude per cycle: Converged once that
// series is judged stationary, holds min_stationary_cycles after its cut, and its mean's 95 %
// half-width is within tolerance x the mean (sim/harmonic_fit.hpp's steady_response_of: the run's
// analysis reports that fit over the cycles judged, so the stop and the result agree).
StopReason judge_host_stop(const std::vector<CycleRecord>& cycles, const RunControlSpec& rc);

}  // namespace rheomap
