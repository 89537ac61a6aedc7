#pragma once
// Constant directional torque rolling friction: a torque mu_r |F_n| times the lever, against the
// relative spin, 0 when the spheres do not turn relative to each other. NoRolling turns it off.
#include "sim/contact/contact_terms.hpp"

namespace rheomap {

struct CdtRolling {
  template <class T>
  [[gnu::always_inline]] static void apply(const ContactLaw& law, const ContactGeometry<T>& g, const NormalContact<T>& nc,
                                           const ContactMotion<T>& m, ContactOutput<T>& out) {
    const Vec3T<T> w_rel = m.w_i - m.w_j;
    const T w_len = lane_sqrt(norm2(w_rel));
    const auto turning = w_len > 0;
    const Vec3T<T> w_hat = (1.0 / w_len) * w_rel;
    const T torque = law.rolling_friction * lane_abs(nc.force);
    const Vec3T<T> t_i = -(torque * g.lever_i_m) * w_hat;
    const Vec3T<T> t_j = (torque * g.lever_j_m) * w_hat;
    out.rolling_i = select(turning, t_i, Vec3T<T>{});
    out.rolling_j = select(turning, t_j, Vec3T<T>{});
    out.torque_i += out.rolling_i;
    out.torque_j += out.rolling_j;
  }
};

struct NoRolling {
  template <class T>
  [[gnu::always_inline]] static void apply(const ContactLaw&, const ContactGeometry<T>&, const NormalContact<T>&,
                                           const ContactMotion<T>&, ContactOutput<T>&) {}
};

}  // namespace rheomap
