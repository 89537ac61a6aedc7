#pragma once
// Viscous damping that gives the coefficient of restitution e for a Hertz contact (Tsuji's form,
// as LIGGGHTS and LAMMPS use it): gamma = damping_ratio sqrt(S m*), damping_ratio from e alone.
#include "sim/contact/contact_terms.hpp"

namespace rheomap {

// -2 sqrt(5/6) beta with beta = ln e / sqrt(ln^2 e + pi^2); 0 for e >= 1.
double damping_ratio_for_restitution(double restitution);

struct RestitutionDamping {
  // The damping coefficient of a spring of stiffness S between effective mass m*.
  template <class T>
  [[gnu::always_inline]] static T coefficient(const ContactLaw& law, T stiffness, T m_star_kg) {
    return law.damping_ratio * lane_sqrt(stiffness * m_star_kg);
  }
};

}  // namespace rheomap
