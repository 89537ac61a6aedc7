#include "sim/contact_law.hpp"

#include <cmath>
#include <numbers>

namespace rheomap {

double damping_ratio_for_restitution(double restitution) {
  if (restitution >= 1.0) return 0.0;
  const double ln_e = std::log(restitution);
  const double beta = ln_e / std::sqrt(ln_e * ln_e + std::numbers::pi * std::numbers::pi);
  return -2.0 * std::sqrt(5.0 / 6.0) * beta;
}

ContactLaw make_contact_law(double E_star_pa, double G_star_pa, double restitution, double friction, double rolling_friction) {
  return {E_star_pa, G_star_pa, damping_ratio_for_restitution(restitution), friction, rolling_friction};
}

}  // namespace rheomap
