#pragma once
// The automatic time step: a fraction of the Rayleigh time, and no more than a
// fraction (times sqrt(e)) of the Hertz contact time at the largest impact speed expected.
#include <string>

#include "sim/scene.hpp"

namespace rheomap {

struct TimeStep {
  double rayleigh_s = 0;        // t_R of the smallest sphere (scaled stiffness)
  double hertz_contact_s = 0;   // shortest t_c (pair or wall) at impact_speed
  double impact_speed_m_s = 0;  // 2 A omega + sqrt(2 g L_z) (+ twice the fastest launched sphere)
  double dt_s = 0;
  std::string limited_by;  // "rayleigh", "hertz" or "fixed"
};

// Hertz contact time 2.87 (m*^2 / (R* E*^2 v))^(1/5) of a head-on impact at speed v.
double hertz_contact_time_s(double m_star_kg, double R_star_m, double E_star_pa, double v_m_s);
// Largest Hertz overlap (15 m* v^2 / (16 E* sqrt(R*)))^(2/5) of an impact at speed v.
double hertz_max_overlap_m(double m_star_kg, double R_star_m, double E_star_pa, double v_m_s);

// The design impact speed of the driven run: 2 A omega + sqrt(2 g L_z) (4 A omega without gravity),
// plus twice the fastest launched sphere.
double drive_impact_speed_m_s(const Scene& s);

// Hertz's largest overlap over d for the scene's pairings (sphere-sphere, sphere-wall) at a
// stiffness scale, each at its own impact speed.
struct HertzOverlap {
  double pair_over_d = 0, wall_over_d = 0;
  double largest() const { return pair_over_d > wall_over_d ? pair_over_d : wall_over_d; }
};
HertzOverlap hertz_overlap_over_d(const Scene& s, double stiffness_scale, double pair_m_s, double wall_m_s);

// The stiffness scale at which Hertz's overlap of the softer pairing at impact speed v is
// numerics.overlap_target_over_d of d (overlap goes as scale^-2/5), at most 1 (real moduli).
double automatic_stiffness_scale(const Scene& s, double impact_speed_m_s);
// The impact speed a settling bed can reach: a fall from the lid.
double settling_impact_speed_m_s(const Scene& s);
TimeStep choose_time_step(const Scene& s, double impact_speed_m_s);

}  // namespace rheomap
