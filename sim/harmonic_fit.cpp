#include "sim/harmonic_fit.hpp"

#include <cmath>
#include <numbers>

namespace rheomap {

void HarmonicFit::add(double t_s, double z_m, double omega_rad_s) {
  const double f[3] = {std::sin(omega_rad_s * t_s), std::cos(omega_rad_s * t_s), 1};
  for (int i = 0; i < 3; ++i) {
    r[i] += f[i] * z_m;
    for (int j = 0; j < 3; ++j) S[i][j] += f[i] * f[j];
  }
  ++samples;
}

bool HarmonicFit::solve(double& amplitude_m, double& lag_rad) const {
  auto det = [](const double m[3][3]) {
    return m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1]) - m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0]) +
           m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0]);
  };
  const double d = det(S);
  if (samples < 8 || !(std::fabs(d) > 0)) return false;
  double x[2];  // Cramer's rule for a and b
  for (int c = 0; c < 2; ++c) {
    double m[3][3];
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) m[i][j] = j == c ? r[i] : S[i][j];
    x[c] = det(m) / d;
  }
  // z = X sin(w t - lag) = X cos(lag) sin(w t) - X sin(lag) cos(w t).
  amplitude_m = std::hypot(x[0], x[1]), lag_rad = std::atan2(-x[1], x[0]);
  return true;
}

SteadyResponse steady_response_of(const std::vector<double>& amplitude_m, const std::vector<double>& lag_rad) {
  std::vector<double> x, lag;
  for (std::size_t c = 0; c < amplitude_m.size() && c < lag_rad.size(); ++c)
    if (std::isfinite(amplitude_m[c]) && std::isfinite(lag_rad[c])) x.push_back(amplitude_m[c]), lag.push_back(lag_rad[c]);
  SteadyResponse s;
  s.fitted_cycles = static_cast<int>(x.size());
  if (x.empty()) return s;
  constexpr double kTurn = 2 * std::numbers::pi;
  const double last = lag.back();
  for (double& l : lag) l += kTurn * std::round((last - l) / kTurn);
  s.cut = mser5_cut(x);
  const auto from = static_cast<long>(s.cut.start);
  s.amplitude_m = batch_means_interval(std::vector<double>(x.begin() + from, x.end()));
  s.lag_rad = batch_means_interval(std::vector<double>(lag.begin() + from, lag.end()));
  s.lag_rad.mean -= kTurn * std::round(s.lag_rad.mean / kTurn);
  return s;
}

}  // namespace rheomap
