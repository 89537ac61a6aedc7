#pragma once
// Damping measures of one run over its recorded steady-state cycles (docs/design.md section 4).
#include <algorithm>
#include <optional>
#include <string>
#include <vector>

#include "sim/run_control.hpp"
#include "sim/run_reader.hpp"

namespace rheomap {

struct MeanSpread {
  double mean = 0, spread = 0;  // spread: standard deviation over cycles
  int cycles = 0;
};
MeanSpread mean_spread(const std::vector<double>& v);  // spread 0 for fewer than two values

struct DampingMeasures {
  MeanSpread dissipated_per_cycle_J;  // work of the walls per cycle
  MeanSpread channels_per_cycle_J;    // sum of the dissipation channels per cycle (the check)
  double channels_vs_work = 0;        // |channels - work| / work over the cycles used
  double reference_energy_J = 0;      // 1/2 M (A omega)^2
  // psi over the stationary window (the recorded cycles where it has no interval), its 95 %
  // half-width; undefined when E_ref = 0 (no drive). A run that run control stopped as converged is
  // judged on the cycles it stopped on; its recorded cycles then check psi (recorded_psi).
  std::optional<double> psi, psi_half_width, loss_factor;
  int judged_cycles = 0;               // cycles the series was judged on (all, but for a converged stop)
  std::optional<double> recorded_psi;  // the recorded cycles' psi, beside a converged stop's
  bool drift_after_stop = false;       // it departs from psi beyond the tolerance and 3 standard errors
  bool resting = false;                // a bed resting on the floor: psi is reported as the bound < psi_floor
  double psi_floor = 0;                // run_control.psi_floor
  double equivalent_viscous_damping_N_s_m = 0;
  MeanSpread apparent_mass_kg, phase_lag_rad;  // first harmonic of the total wall force, per cycle
  bool steady = false;
  std::string steady_test;  // what was compared, with the numbers
  bool period_two = false;  // alternate cycles dissipate differently: the motion repeats every 2 cycles
  std::string period_two_test;
  int first_cycle = 0, last_cycle = 0;
  CycleSeries series;
  std::vector<std::string> warnings;
  // The motion's period in drive cycles: the per-cycle series' (1-4), or 2 where alternate cycles
  // dissipate differently; what phase bins fold over.
  int motion_period_cycles() const { return std::max(series.period_cycles, period_two ? 2 : 1); }
};

// judged_cycles > 0: the run stopped converged after that many cycles (summary.json's
// run_control.judged_at_cycle); psi and its interval are then those of the first judged_cycles.
DampingMeasures damping_measures(const RunReader& run, int judged_cycles = 0);

// psi as a reader should see it: "< 0.005" for a resting bed, "0.234 +- 0.005" with its interval
// (to the interval's digits), the value alone without one, "undefined" without a drive.
std::string psi_text(const DampingMeasures& d);

// First harmonic of f(t) sampled at t (least squares c0 + a cos wt + b sin wt): amplitude and phase
// theta with f ~ c0 + R sin(w t + theta).
void first_harmonic(const std::vector<double>& t, const std::vector<double>& f, double omega, double& c0, double& R,
                    double& theta);

}  // namespace rheomap
