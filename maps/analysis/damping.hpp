#pragma once
// Damping measures of one run over its recorded steady-state cycles (docs/design.md section 4).
#include <optional>
#include <string>
#include <vector>

#include "sim/cycle_statistics.hpp"
#include "sim/run_reader.hpp"

namespace rheomap {

struct MeanSpread {
  double mean = 0, spread = 0;  // spread: standard deviation over cycles
  int cycles = 0;
};

// The wall work per cycle over the whole drive as a series: where it becomes stationary (MSER-5),
// the motion's period, the mean's 95 % interval by batch means over whole periods from there on,
// and whether it holds two levels (sim/cycle_statistics.hpp).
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

struct DampingMeasures {
  MeanSpread dissipated_per_cycle_J;       // work of the walls per cycle
  MeanSpread channels_per_cycle_J;         // sum of the dissipation channels per cycle (the check)
  double channels_vs_work = 0;             // |channels - work| / work over the cycles used
  double reference_energy_J = 0;           // 1/2 M (A omega)^2
  std::optional<double> psi, loss_factor;  // undefined when E_ref = 0 (no drive)
  double equivalent_viscous_damping_N_s_m = 0;
  MeanSpread apparent_mass_kg, phase_lag_rad;  // first harmonic of the total wall force, per cycle
  bool steady = false;
  std::string steady_test;  // what was compared, with the numbers
  bool period_two = false;  // alternate cycles dissipate differently: the motion repeats every 2 cycles
  std::string period_two_test;
  int first_cycle = 0, last_cycle = 0;
  CycleSeries series;
  std::vector<std::string> warnings;
};

DampingMeasures damping_measures(const RunReader& run);

// First harmonic of f(t) sampled at t (least squares c0 + a cos wt + b sin wt): amplitude and phase
// theta with f ~ c0 + R sin(w t + theta).
void first_harmonic(const std::vector<double>& t, const std::vector<double>& f, double omega, double& c0, double& R,
                    double& theta);

}  // namespace rheomap
