#include "accuracy.hpp"

#include <algorithm>
#include <cmath>

namespace rheomap {

int accuracy_reference(const std::vector<AccuracySetting>& s) {
  int best = -1;
  for (int k = 0; k < static_cast<int>(s.size()); ++k) {
    if (!s[k].ok || s[k].twin) continue;
    if (best < 0 || s[k].stiffness_scale > s[best].stiffness_scale ||
        (s[k].stiffness_scale == s[best].stiffness_scale && s[k].step_scale < s[best].step_scale))
      best = k;
  }
  return best;
}

void compare_to_reference(std::vector<AccuracySetting>& s, int reference) {
  if (reference < 0) return;
  const AccuracySetting& r = s[reference];
  const double peak = *std::max_element(r.phi_profile.begin(), r.phi_profile.end());
  for (auto& x : s) {
    if (!x.ok) continue;
    x.psi_error = r.psi != 0 ? std::fabs(x.psi - r.psi) / std::fabs(r.psi) : std::fabs(x.psi);
    x.height_error = std::fabs(x.mean_height_m - r.mean_height_m) / r.mean_height_m;
    double sum = 0;
    const std::size_t n = std::min(x.phi_profile.size(), r.phi_profile.size());
    for (std::size_t k = 0; k < n; ++k) sum += std::pow(x.phi_profile[k] - r.phi_profile[k], 2);
    x.profile_error = n && peak > 0 ? std::sqrt(sum / n) / peak : 0;
    x.phase_changed = x.phase != r.phase;
  }
}

int cheapest_within(const std::vector<AccuracySetting>& s, double tol) {
  int best = -1;
  for (int k = 0; k < static_cast<int>(s.size()); ++k) {
    const auto& x = s[k];
    if (!x.ok || x.twin || x.phase_changed || x.psi_error > tol || x.height_error > tol || x.profile_error > tol) continue;
    if (best < 0 || x.wall_s < s[best].wall_s) best = k;
  }
  return best;
}

double run_to_run_spread(const std::vector<AccuracySetting>& s) {
  for (const auto& x : s)
    if (x.twin && x.ok) return x.psi_error;
  return -1;
}

double profile_centroid_m(const std::vector<double>& phi, double dz_m) {
  double m = 0, mz = 0;
  for (std::size_t k = 0; k < phi.size(); ++k)
    if (std::isfinite(phi[k])) m += phi[k], mz += phi[k] * (k + 0.5) * dz_m;
  return m > 0 ? mz / m : 0;
}

}  // namespace rheomap
