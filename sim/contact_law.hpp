#pragma once
// Hertz-Mindlin (no slip) with restitution-based damping, Coulomb cap and
// constant-directional-torque rolling friction. One code path serves
// particle-particle and particle-wall contacts: a wall is a partner of infinite
// radius and mass, moving with the container and not rotating.
#include <cmath>

#include "lanes.hpp"
#include "vec3.hpp"

namespace rheomap {

// Constants of one kind of contact (a material pair), fixed for a run.
struct ContactLaw {
  double E_star_pa = 0;     // effective Young's modulus (already stiffness-scaled)
  double G_star_pa = 0;     // effective shear modulus
  double damping_ratio = 0; // -2 sqrt(5/6) beta, beta = ln e / sqrt(ln^2 e + pi^2); >= 0
  double friction = 0;      // Coulomb mu_s
  double rolling_friction = 0;  // mu_r
};

double damping_ratio_for_restitution(double restitution);
ContactLaw make_contact_law(double E_star_pa, double G_star_pa, double restitution, double friction,
                            double rolling_friction);

// The law below takes T = double (one contact) or T = Lanes (kLanes contacts, lanes.hpp): it has
// no branches, only selects, and each lane does the scalar operations in the scalar order.

// Geometry of one contact, normal n pointing from partner j to particle i.
template <class T>
struct ContactGeometry {
  Vec3T<T> n;
  T overlap_m;
  T R_star_m;   // effective radius
  T m_star_kg;  // effective mass
  T lever_i_m;  // centre-to-contact distance of i
  T lever_j_m;  // of j (0 for a wall)
};

// The tangential history of one contact: the spring (at half steps) and the stiffness it had. Stored
// as SpringState<double> (TangentialSpring) and read and rewritten by the law as it is stored.
template <class T>
struct SpringState {
  Vec3T<T> xi;
  T stiffness{};  // S_t of the last step, to book the energy of stiffening exactly
  Vec3T<T> force;  // F_t of the last step
  T pending_J{};   // its work not yet booked, less the part that needs v(t+dt/2)
  T sliding{};     // 0 or 1
};
using TangentialSpring = SpringState<double>;

// Energy channels of one contact in one step (J), all >= 0 for a passive contact. The late work
// of the last step's spring goes to the channel of the last step's state (sliding or not). Rolling
// friction is booked per sphere, at the kick, from the torques below (System::forces_and_kick).
template <class T>
struct ContactPower {
  T normal_damping{};
  T late_sliding{}, late_tangential{};
  T stiffening{};  // 1/2 dS_t |xi|^2: energy the tangential spring gains as it stiffens
  T sliding{}, tangential_damping{};
};

// What the contact does to i (j receives -force and torque_j).
template <class T>
struct ContactOutput {
  Vec3T<T> force_i;
  Vec3T<T> torque_i;
  Vec3T<T> torque_j;
  // The rolling-friction parts of torque_i and torque_j. Their work needs omega averaged over the
  // step, known only after the kick: booked at the prediction omega(t) instead, a sphere whose
  // spin chatters about 0 (a bed at rest) books several times the energy it loses.
  Vec3T<T> rolling_i, rolling_j;
  T elastic_J;  // stored normal + tangential elastic energy
};

// v_rel: velocity at t (predicted) of i's contact point minus j's; v_half: the same from the
// leapfrog velocities of the last step; w_i, w_j: angular velocities at t (0 for a wall).
// spring: the tangential history, updated in place; p: this contact's energy channels.
template <bool Tangential, bool Rolling, class T>
[[gnu::always_inline]] inline ContactOutput<T> hertz_mindlin(const ContactLaw& law, const ContactGeometry<T>& g,
                                                             Vec3T<T> v_rel, Vec3T<T> v_half, Vec3T<T> w_i,
                                                             Vec3T<T> w_j, SpringState<T>& spring, double dt,
                                                             ContactPower<T>& p) {
  const T zero{}, one = zero + 1.0;
  ContactOutput<T> out{};
  const T delta = g.overlap_m;
  const T sqrt_Rd = lane_sqrt(g.R_star_m * delta);
  const T S_n = 2.0 * law.E_star_pa * sqrt_Rd;
  const T v_n = dot(v_rel, g.n);
  const T gamma_n = law.damping_ratio * lane_sqrt(S_n * g.m_star_kg);
  const T F_el = (2.0 / 3.0) * S_n * delta;  // = 4/3 E* sqrt(R*) delta^(3/2)
  const T F_n = F_el - gamma_n * v_n;         // not clipped: clipping raises e
  out.elastic_J = 0.4 * F_el * delta;         // 8/15 E* sqrt(R*) delta^(5/2)
  p.normal_damping = gamma_n * v_n * v_n * dt;
  Vec3T<T> force = F_n * g.n;

  if constexpr (Tangential) {
    Vec3T<T> xi = spring.xi;
    const Vec3T<T> v_t = v_rel - v_n * g.n;
    const Vec3T<T> v_half_t = v_half - dot(v_half, g.n) * g.n;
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
    const T S_t = 8.0 * law.G_star_pa * sqrt_Rd;
    const T gamma_t = law.damping_ratio * lane_sqrt(S_t * g.m_star_kg);
    // Total-form Mindlin: the spring's energy 1/2 S_t |xi|^2 also changes as S_t follows the
    // overlap, without any work being done; booked exactly from the last step's stiffness.
    p.stiffening = 0.5 * (S_t - spring.stiffness) * norm2(xi);
    spring.stiffness = S_t;
    const T spring_before = 0.5 * S_t * norm2(xi);
    // The spring is kept at half steps, like the velocities: the force uses its value at t,
    // xi(t) = xi(t - dt/2) + v_t dt/2, so the spring's work equals its change of energy.
    const Vec3T<T> xi_mid = xi + (0.5 * dt) * v_t;
    const Vec3T<T> F_stick = -S_t * xi_mid - gamma_t * v_t;
    const T cap = law.friction * lane_abs(F_n);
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

  if constexpr (Rolling) {
    const Vec3T<T> w_rel = w_i - w_j;
    const T w_len = lane_sqrt(norm2(w_rel));
    const auto turning = w_len > 0;
    const Vec3T<T> w_hat = (1.0 / w_len) * w_rel;
    const T torque = law.rolling_friction * lane_abs(F_n);
    const Vec3T<T> t_i = -(torque * g.lever_i_m) * w_hat;
    const Vec3T<T> t_j = (torque * g.lever_j_m) * w_hat;
    out.rolling_i = select(turning, t_i, Vec3T<T>{});
    out.rolling_j = select(turning, t_j, Vec3T<T>{});
    out.torque_i += out.rolling_i;
    out.torque_j += out.rolling_j;
  }
  out.force_i = force;
  return out;
}

}  // namespace rheomap
