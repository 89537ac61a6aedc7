#pragma once
// Mindlin's no-slip tangential spring (total form, S_t = 8 G* sqrt(R* delta)), damped like the
// normal one and capped by Coulomb friction mu_s |F_n|. Kept at half steps like the velocities, so
// the spring's work equals its change of energy; NoTangential is the frictionless choice.
#include "sim/contact/contact_terms.hpp"

namespace rheomap {

template <class Damping>
struct MindlinTangential {
  template <class T>
  [[gnu::always_inline]] static void apply(const ContactLaw& law, const ContactGeometry<T>& g, const NormalContact<T>& nc,
                                           const ContactMotion<T>& m, SpringState<T>& spring, double dt, ContactPower<T>& p,
                                           ContactOutput<T>& out, Vec3T<T>& force) {
    const T zero{}, one = zero + 1.0;
    Vec3T<T> xi = spring.xi;
    const Vec3T<T> v_t = m.v_rel - nc.v_n * g.n;
    const Vec3T<T> v_half_t = m.v_half - dot(m.v_half, g.n) * g.n;
    // The force of the last step did its work over the actual motion, (v(t-dt/2) + v(t+dt/2))/2;
    // it was booked with the prediction v(t), so the difference is booked now that v(t+dt/2) is known.
    const T late = spring.pending_J - 0.5 * dt * dot(spring.force, v_half_t);
    const auto was_sliding = flag_set(spring.sliding);
    p.late_sliding = select(was_sliding, late, zero);
    p.late_tangential = select(was_sliding, zero, late);
    // Keep the spring in the current tangent plane at its old length, so it neither grows nor
    // leaks through the normal force as the contact rolls.
    const T xi_len2 = norm2(xi);
    xi -= dot(xi, g.n) * g.n;
    const T proj_len2 = norm2(xi);
    xi = select(proj_len2 > 0, lane_sqrt(xi_len2 / proj_len2), one) * xi;
    const T S_t = 8.0 * law.G_star_pa * nc.sqrt_Rd;
    const T gamma_t = Damping::coefficient(law, S_t, g.m_star_kg);
    // Total-form Mindlin: the spring's energy 1/2 S_t |xi|^2 also changes as S_t follows the
    // overlap, without any work being done; booked exactly from the last step's stiffness.
    p.stiffening = 0.5 * (S_t - spring.stiffness) * norm2(xi);
    spring.stiffness = S_t;
    const T spring_before = 0.5 * S_t * norm2(xi);
    // The force uses the spring at t, xi(t) = xi(t - dt/2) + v_t dt/2.
    const Vec3T<T> xi_mid = xi + (0.5 * dt) * v_t;
    const Vec3T<T> F_stick = -S_t * xi_mid - gamma_t * v_t;
    const T cap = law.friction * lane_abs(nc.force);
    const T F_t_len2 = norm2(F_stick);
    const auto sliding = F_t_len2 > cap * cap;
    // Slip: the force is the Coulomb cap and the spring is set to match it. What the cap's
    // force takes from the relative motion, less what the spring keeps, is lost to sliding.
    const Vec3T<T> F_slip = (cap / lane_sqrt(F_t_len2)) * F_stick;
    const Vec3T<T> xi_slip = (-1.0 / S_t) * (F_slip + gamma_t * v_t) + (0.5 * dt) * v_t;
    const T slip_J = -dot(F_slip, v_t) * dt - (0.5 * S_t * norm2(xi_slip) - spring_before);
    const Vec3T<T> F_t = select(sliding, F_slip, F_stick);
    xi = select(sliding, xi_slip, xi_mid + (0.5 * dt) * v_t);
    p.sliding = select(sliding, slip_J, zero);
    p.tangential_damping = select(sliding, zero, gamma_t * norm2(v_t) * dt);
    spring.xi = xi;
    spring.sliding = select(sliding, one, zero);
    spring.force = F_t;
    spring.pending_J = -dot(F_t, 0.5 * v_half_t - v_t) * dt;
    out.elastic_J += 0.5 * S_t * norm2(xi);
    force += F_t;
    const Vec3T<T> nxF = cross(g.n, F_t);
    out.torque_i = -g.lever_i_m * nxF;
    out.torque_j = -g.lever_j_m * nxF;
  }
};

struct NoTangential {
  template <class T>
  [[gnu::always_inline]] static void apply(const ContactLaw&, const ContactGeometry<T>&, const NormalContact<T>&,
                                           const ContactMotion<T>&, SpringState<T>&, double, ContactPower<T>&, ContactOutput<T>&,
                                           Vec3T<T>&) {}
};

}  // namespace rheomap
