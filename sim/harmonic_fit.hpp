#pragma once
// A host's motion per drive cycle: the box's z over the cycle's energy samples fitted as
// a sin(w t) + b cos(w t) + c by least squares (its amplitude X and lag behind the excitation), and
// the steady response over those cycles. The run fits each cycle as it goes (run.h5 /cycles/
// host_amplitude_m, host_lag_rad); a host's run control judges, and the run's analysis reports, the
// one steady response below over the same cycles.
#include <vector>

#include "sim/cycle_statistics.hpp"

namespace rheomap {

struct HarmonicFit {
  double S[3][3] = {}, r[3] = {};  // the normal equations, summed sample by sample
  int samples = 0;
  void add(double t_s, double z_m, double omega_rad_s);
  // z = X sin(w t - lag); false with fewer than 8 samples or a singular system.
  bool solve(double& amplitude_m, double& lag_rad) const;
};

// The cycles' fits as one steady response: the cycles whose fit failed (NaN) left out, the amplitude
// series' warm-up cut (MSER-5), and the 95 % intervals (batch means) of the mean amplitude and lag
// after it. Each lag is taken within pi of the last cycle's: while the ringing beats against the
// drive the fitted lag turns through whole turns, which must not be counted.
struct SteadyResponse {
  WarmUpCut cut;              // over the fitted cycles
  int fitted_cycles = 0;      // the cycles with a fit
  MeanInterval amplitude_m;   // half_width -1: too few stationary cycles, or too correlated, for one
  MeanInterval lag_rad;       // its mean in [-pi, pi]
  bool stationary() const { return cut.judged && cut.stationary; }
  int stationary_cycles() const { return fitted_cycles - static_cast<int>(cut.start); }
};
SteadyResponse steady_response_of(const std::vector<double>& amplitude_m, const std::vector<double>& lag_rad);

}  // namespace rheomap
