#include "sim/time_step.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "sim/drive.hpp"

namespace rheomap {

double hertz_contact_time_s(double m_star, double R_star, double E_star, double v) {
  return 2.87 * std::pow(m_star * m_star / (R_star * E_star * E_star * v), 0.2);
}

double hertz_max_overlap_m(double m_star, double R_star, double E_star, double v) {
  return std::pow(15.0 * m_star * v * v / (16.0 * E_star * std::sqrt(R_star)), 0.4);
}

double drive_impact_speed_m_s(const Scene& s) {
  const double g = norm(s.gravity_m_s2);
  const double box_m_s = s.drive.driven() ? drive::twice_peak_box_speed_m_s(s.drive.amplitude_m, s.drive.frequency_hz) : 0.0;
  double launched = 0;  // explicit spheres may be launched; two can meet head-on
  for (const auto& p : s.particles.explicit_particles) launched = std::max(launched, 2 * norm(p.velocity_m_s));
  // Weightless, nothing slows a sphere between walls: thrown off one at 2 A omega, it can meet the
  // other closing on it (the fall's term, which covers this under gravity, is 0).
  const double between_walls = g > 0 ? std::sqrt(2 * g * s.container.size_m.z) : box_m_s;
  return box_m_s + between_walls + launched;
}

double settling_impact_speed_m_s(const Scene& s) { return std::sqrt(2 * norm(s.gravity_m_s2) * s.container.size_m.z); }

HertzOverlap hertz_overlap_over_d(const Scene& s, double stiffness_scale, double pair_m_s, double wall_m_s) {
  const Material& pm = s.material(s.particles.material);
  const Material& wm = s.material(s.container.wall_material);
  // Overlap over d is the same for every size at one speed (delta ~ R v^4/5): the mean sphere stands for all.
  const double d = s.particles.mean_diameter_m(), R = d / 2;
  const double m = pm.density_kg_m3 * std::numbers::pi / 6 * d * d * d;
  return {hertz_max_overlap_m(m / 2, R / 2, effective_youngs_pa(pm, pm, stiffness_scale), pair_m_s) / d,
          hertz_max_overlap_m(m, R, effective_youngs_pa(pm, wm, stiffness_scale), wall_m_s) / d};
}

double automatic_stiffness_scale(const Scene& s, double v) {
  const double real = hertz_overlap_over_d(s, 1.0, v, v).largest();
  return std::min(1.0, std::pow(real / s.numerics.overlap_target_over_d, 2.5));
}

TimeStep choose_time_step(const Scene& s, double v) {
  TimeStep ts;
  const Material& pm = s.material(s.particles.material);
  const Material& wm = s.material(s.container.wall_material);
  const double R = 0.5 * s.particles.min_diameter_m();
  const double G = s.numerics.stiffness_scale * pm.shear_modulus_pa();
  ts.rayleigh_s = std::numbers::pi * R * std::sqrt(pm.density_kg_m3 / G) / (0.1631 * pm.poisson + 0.8766);
  // The smallest sphere has the shortest contacts (t_c scales with R at fixed density).
  const double m = pm.density_kg_m3 * 4.0 / 3.0 * std::numbers::pi * R * R * R;
  ts.impact_speed_m_s = std::max(v, 1e-3);
  const double tc_pair =
      hertz_contact_time_s(m / 2, R / 2, effective_youngs_pa(pm, pm, s.numerics.stiffness_scale), ts.impact_speed_m_s);
  const double tc_wall = hertz_contact_time_s(m, R, effective_youngs_pa(pm, wm, s.numerics.stiffness_scale), ts.impact_speed_m_s);
  ts.hertz_contact_s = std::min(tc_pair, tc_wall);
  const double by_rayleigh = s.numerics.step_scale * s.numerics.rayleigh_fraction * ts.rayleigh_s;
  // Damped contacts end sooner and their damping force needs resolving: scale the limit by sqrt(e)
  // (measured: e = 0.2 at t_c/40 misses its restitution by 1.5 %, at t_c/89 by < 0.5 %).
  const double e_min = std::min(s.contact.pair.restitution, s.contact.wall.restitution);
  const double by_hertz = s.numerics.step_scale * s.numerics.contact_time_fraction * std::sqrt(e_min) * ts.hertz_contact_s;
  if (s.numerics.dt_s > 0) {
    ts.dt_s = s.numerics.dt_s;
    ts.limited_by = "fixed";
  } else if (by_rayleigh <= by_hertz) {
    ts.dt_s = by_rayleigh;
    ts.limited_by = "rayleigh";
  } else {
    ts.dt_s = by_hertz;
    ts.limited_by = "hertz";
  }
  return ts;
}

}  // namespace rheomap
