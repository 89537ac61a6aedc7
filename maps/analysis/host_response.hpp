#pragma once
// A host's steady response read from its runs, and the frequency response it makes: per drive
// cycle, the box's z(t) over that cycle fitted as a sin(w t) + b cos(w t) + c (amplitude and lag
// behind the excitation, fitted by the run: sim/harmonic_fit.hpp); the warm-up cut of the amplitude
// series (MSER-5) and 95 % intervals of the mean amplitude and lag over the stationary cycles (batch
// means, sim/cycle_statistics.hpp), as the host's run control judged them. Over
// frequencies: the peak, the effective damping ratio from the peak's amplification and from the
// half-power bandwidth, the resonance against the empty host's and the rigid added mass's.
#include <optional>
#include <string>
#include <vector>

#include "sim/harmonic_fit.hpp"
#include "sim/host.hpp"
#include "sim/run_reader.hpp"

namespace rheomap {

struct MeasuredResponse {
  double frequency_hz = 0;
  double amplitude_m = 0, amplitude_half_width_m = -1;  // -1: too few stationary cycles for an interval
  double lag_rad = 0, lag_half_width_rad = -1;
  int cycles = 0, warm_up_cycles = 0;
  bool stationary = false;  // the amplitude series no longer drifts after the cut
};
MeasuredResponse measured_response(double frequency_hz, const SteadyResponse& s);
// From run.h5's per-cycle fits (/cycles/host_amplitude_m, host_lag_rad), over the first
// judged_cycles (a converged stop's: what run control judged; 0: all). Throws h5::Error for a file
// without them (a run from before 2026-12-21: run it again).
MeasuredResponse measure_host_response(const RunReader& run, int judged_cycles);

struct FrequencyResponse {
  HostSpec host;
  double particle_mass_kg = 0;
  std::vector<MeasuredResponse> points;  // by frequency
  double peak_hz = 0, peak_amplitude_m = 0;  // the largest, refined through its neighbours (exact for a linear oscillator)
  double peak_half_width_m = -1;             // the 95 % half-width of the largest point's amplitude (-1: none)
  double amplification = 0;                 // at the peak: X k / F0 (force) or X / Y (base)
  double zeta_from_peak = 0;                // the SDOF whose peak amplification that is
  std::optional<double> zeta_half_power;    // (f2 - f1) / (2 f_peak), where both sides fall below peak / sqrt 2
  double empty_hz = 0, rigid_hz = 0;        // sqrt(k / M) and sqrt(k / (M + m)), / (2 pi)
  double empty_peak_m = 0;  // the empty host's exact peak
  double rigid_peak_m = 0;  // the bed held rigid: its exact peak
  // What the particles' motion takes off the peak: 1 - X_peak / X_peak of the same mass held rigid
  // (the damping a design buys beyond its mass), and against the empty host.
  double reduction_vs_rigid() const { return rigid_peak_m > 0 ? 1 - peak_amplitude_m / rigid_peak_m : 0.0; }
  double reduction_vs_empty() const { return empty_peak_m > 0 ? 1 - peak_amplitude_m / empty_peak_m : 0.0; }

  // frf.csv: a row per frequency, the run's response beside the empty host's and the rigid added
  // mass's exact ones; frf.json: the host, the peak, the damping ratios and the resonances.
  void write_csv(const std::string& path) const;
  void write_json(const std::string& path) const;
};
FrequencyResponse frequency_response(const HostSpec& h, double particle_mass_kg, std::vector<MeasuredResponse> points);

// Designs of a damper compared on one host (rheomap frf --design): each one's response, ranked by
// the peak reduction against its own mass held rigid, largest first (a design without a measured
// point last). designs.csv: a row per design in that order (its files frf_dNN.*), the reduction
// with its interval.
struct DesignResponse {
  std::string name;  // "particles.count = 30"
  FrequencyResponse response;
};
std::vector<int> ranked_by_reduction(const std::vector<DesignResponse>& designs);
void write_design_ranking(const std::string& path, const std::vector<DesignResponse>& designs, const std::vector<int>& order);

}  // namespace rheomap
