#pragma once
// A host's steady response read from its runs, and the frequency response it makes: per drive
// cycle, the box's z(t) over that cycle fitted as a sin(w t) + b cos(w t) + c (amplitude and lag
// behind the excitation); the warm-up cut of the amplitude series (MSER-5) and 95 % intervals of the
// mean amplitude and lag over the stationary cycles (batch means, sim/cycle_statistics.hpp). Over
// frequencies: the peak, the effective damping ratio from the peak's amplification and from the
// half-power bandwidth, the resonance against the empty host's and the rigid added mass's.
#include <optional>
#include <string>
#include <vector>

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
// From run.h5's box series (/energy/container_z_m). Throws h5::Error for a file without one.
MeasuredResponse measure_host_response(const RunReader& run);

struct FrequencyResponse {
  HostSpec host;
  double particle_mass_kg = 0;
  std::vector<MeasuredResponse> points;  // by frequency
  double peak_hz = 0, peak_amplitude_m = 0;  // the largest, refined by a parabola through its neighbours
  double amplification = 0;                 // at the peak: X k / F0 (force) or X / Y (base)
  double zeta_from_peak = 0;                // the SDOF whose peak amplification that is
  std::optional<double> zeta_half_power;    // (f2 - f1) / (2 f_peak), where both sides fall below peak / sqrt 2
  double empty_hz = 0, rigid_hz = 0;        // sqrt(k / M) and sqrt(k / (M + m)), / (2 pi)

  // frf.csv: a row per frequency, the run's response beside the empty host's and the rigid added
  // mass's exact ones; frf.json: the host, the peak, the damping ratios and the resonances.
  void write_csv(const std::string& path) const;
  void write_json(const std::string& path) const;
};
FrequencyResponse frequency_response(const HostSpec& h, double particle_mass_kg, std::vector<MeasuredResponse> points);

}  // namespace rheomap
