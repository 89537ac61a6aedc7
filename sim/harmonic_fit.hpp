#pragma once
// A host's motion per drive cycle: the box's z over the cycle's energy samples fitted as
// a sin(w t) + b cos(w t) + c by least squares (its amplitude X and lag behind the excitation), and
// the steady amplitude of that series. The run fits each cycle as it goes (run.h5 /cycles/
// host_amplitude_m, host_lag_rad); a host's run control and rheomap frf judge the same series.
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

// The amplitude series' warm-up cut (MSER-5) and its mean's 95 % interval after it (batch means).
struct SteadyAmplitude {
  WarmUpCut cut;
  MeanInterval amplitude_m;
};
SteadyAmplitude steady_amplitude(const std::vector<double>& amplitude_m);

}  // namespace rheomap
