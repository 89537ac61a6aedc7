#pragma once
// Hertz's normal spring: S_n = 2 E* sqrt(R* delta), F_el = 2/3 S_n delta = 4/3 E* sqrt(R*) delta^(3/2),
// stored energy 2/5 F_el delta = 8/15 E* sqrt(R*) delta^(5/2).
#include "sim/contact/contact_terms.hpp"

namespace rheomap {

struct NormalHertz {
  template <class T>
  struct Spring {
    T sqrt_Rd, stiffness, force, energy_J;
  };
  template <class T>
  [[gnu::always_inline]] static Spring<T> spring(const ContactLaw& law, const ContactGeometry<T>& g) {
    const T sqrt_Rd = lane_sqrt(g.R_star_m * g.overlap_m);
    const T S_n = 2.0 * law.E_star_pa * sqrt_Rd;
    const T F_el = (2.0 / 3.0) * S_n * g.overlap_m;
    return {sqrt_Rd, S_n, F_el, 0.4 * F_el * g.overlap_m};
  }
};

}  // namespace rheomap
