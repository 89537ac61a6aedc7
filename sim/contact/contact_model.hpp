#pragma once
// A contact model composed at compile time from its sub-laws (one file each): a normal spring, its
// damping, a tangential law and a rolling law. One code path serves particle-particle and
// particle-wall contacts: a wall is a partner of infinite radius and mass, moving with the
// container and not rotating.
#include "sim/contact/contact_terms.hpp"

namespace rheomap {

template <class Normal, class Damping, class Tangential, class Rolling>
struct ContactModel {
  template <class T>
  [[gnu::always_inline]] static ContactOutput<T> apply(const ContactLaw& law, const ContactGeometry<T>& g,
                                                       const ContactMotion<T>& m, SpringState<T>& spring, double dt,
                                                       ContactPower<T>& p) {
    ContactOutput<T> out{};
    const auto spring_n = Normal::spring(law, g);
    const T v_n = dot(m.v_rel, g.n);
    const T gamma_n = Damping::coefficient(law, spring_n.stiffness, g.m_star_kg);
    const NormalContact<T> nc{spring_n.sqrt_Rd, v_n, spring_n.force - gamma_n * v_n};  // not clipped: clipping raises e
    out.elastic_J = spring_n.energy_J;
    p.normal_damping = gamma_n * v_n * v_n * dt;
    Vec3T<T> force = nc.force * g.n;
    Tangential::apply(law, g, nc, m, spring, dt, p, out, force);
    Rolling::apply(law, g, nc, m, out);
    out.force_i = force;
    return out;
  }
};

}  // namespace rheomap
