#pragma once
// Hertz-Mindlin (no slip) with restitution-based damping, Coulomb cap and
// constant-directional-torque rolling friction. One code path serves
// particle-particle and particle-wall contacts: a wall is a partner of infinite
// radius and mass, moving with the container and not rotating.
#include <cmath>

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

// Geometry of one contact, normal n pointing from partner j to particle i.
struct ContactGeometry {
  Vec3 n;
  double overlap_m;
  double R_star_m;   // effective radius
  double m_star_kg;  // effective mass
  double lever_i_m;  // centre-to-contact distance of i
  double lever_j_m;  // of j (0 for a wall)
};

// The tangential history of one contact: the spring (at half steps) and the stiffness it had.
struct TangentialSpring {
  Vec3 xi;
  double stiffness = 0;  // S_t of the last step, to book the energy of stiffening exactly
  Vec3 force;            // F_t of the last step
  double pending_J = 0;  // its work not yet booked, less the part that needs v(t+dt/2)
  bool sliding = false;
};

// Energy channels of one contact in one step (J), all >= 0 for a passive contact.
struct ContactPower {
  double normal_damping = 0;
  double tangential_damping = 0;
  double sliding = 0;
  double rolling = 0;
  double stiffening = 0;  // 1/2 dS_t |xi|^2: energy the tangential spring gains as it stiffens
};

// What the contact does to i (j receives -force and torque_j).
struct ContactOutput {
  Vec3 force_i;
  Vec3 torque_i;
  Vec3 torque_j;
  double normal_force_n;  // signed magnitude along n (positive = repulsive)
  double elastic_J;       // stored normal + tangential elastic energy
};

// v_rel: velocity at t (predicted) of i's contact point minus j's; v_half: the same from the
// leapfrog velocities of the last step; w_i, w_j: angular velocities at t (0 for a wall).
// spring: the tangential history, updated in place.
template <bool Tangential, bool Rolling>
[[gnu::always_inline]] inline ContactOutput hertz_mindlin(const ContactLaw& law, const ContactGeometry& g, Vec3 v_rel, Vec3 v_half,
                                   Vec3 w_i, Vec3 w_j, TangentialSpring& spring, double dt, ContactPower& p) {
  ContactOutput out{};
  const double delta = g.overlap_m;
  const double sqrt_Rd = std::sqrt(g.R_star_m * delta);
  const double S_n = 2.0 * law.E_star_pa * sqrt_Rd;
  const double v_n = dot(v_rel, g.n);
  const double gamma_n = law.damping_ratio * std::sqrt(S_n * g.m_star_kg);
  const double F_el = (2.0 / 3.0) * S_n * delta;  // = 4/3 E* sqrt(R*) delta^(3/2)
  const double F_n = F_el - gamma_n * v_n;         // not clipped: clipping raises e
  out.normal_force_n = F_n;
  out.elastic_J = 0.4 * F_el * delta;              // 8/15 E* sqrt(R*) delta^(5/2)
  p.normal_damping += gamma_n * v_n * v_n * dt;
  Vec3 force = F_n * g.n;

  if constexpr (Tangential) {
    Vec3& xi = spring.xi;
    const Vec3 v_t = v_rel - v_n * g.n;
    const Vec3 v_half_t = v_half - dot(v_half, g.n) * g.n;
    // The force of the last step did its work over the actual motion, (v(t-dt/2) + v(t+dt/2))/2;
    // it was booked with the prediction v(t), so the difference is booked now that v(t+dt/2) is known.
    const double late = spring.pending_J - 0.5 * dt * dot(spring.force, v_half_t);
    (spring.sliding ? p.sliding : p.tangential_damping) += late;
    // Keep the spring in the current tangent plane at its old length, so it neither grows nor
    // leaks through the normal force as the contact rolls.
    const double xi_len2 = norm2(xi);
    xi -= dot(xi, g.n) * g.n;
    const double proj_len2 = norm2(xi);
    if (proj_len2 > 0) xi = std::sqrt(xi_len2 / proj_len2) * xi;
    const double S_t = 8.0 * law.G_star_pa * sqrt_Rd;
    const double gamma_t = law.damping_ratio * std::sqrt(S_t * g.m_star_kg);
    // Total-form Mindlin: the spring's energy 1/2 S_t |xi|^2 also changes as S_t follows the
    // overlap, without any work being done; booked exactly from the last step's stiffness.
    p.stiffening += 0.5 * (S_t - spring.stiffness) * norm2(xi);
    spring.stiffness = S_t;
    const double spring_before = 0.5 * S_t * norm2(xi);
    // The spring is kept at half steps, like the velocities: the force uses its value at t,
    // xi(t) = xi(t - dt/2) + v_t dt/2, so the spring's work equals its change of energy.
    const Vec3 xi_mid = xi + (0.5 * dt) * v_t;
    Vec3 F_t = -S_t * xi_mid - gamma_t * v_t;
    const double cap = law.friction * std::fabs(F_n);
    const double F_t_len2 = norm2(F_t);
    spring.sliding = F_t_len2 > cap * cap;
    if (spring.sliding) {
      // Slip: the force is the Coulomb cap and the spring is set to match it. What the cap's
      // force takes from the relative motion, less what the spring keeps, is lost to sliding.
      F_t = (cap / std::sqrt(F_t_len2)) * F_t;
      xi = (-1.0 / S_t) * (F_t + gamma_t * v_t) + (0.5 * dt) * v_t;
      p.sliding += -dot(F_t, v_t) * dt - (0.5 * S_t * norm2(xi) - spring_before);
    } else {
      xi = xi_mid + (0.5 * dt) * v_t;
      p.tangential_damping += gamma_t * norm2(v_t) * dt;
    }
    spring.force = F_t;
    spring.pending_J = -dot(F_t, 0.5 * v_half_t - v_t) * dt;
    out.elastic_J += 0.5 * S_t * norm2(xi);
    force += F_t;
    const Vec3 nxF = cross(g.n, F_t);
    out.torque_i = -g.lever_i_m * nxF;
    out.torque_j = -g.lever_j_m * nxF;
  }

  if constexpr (Rolling) {
    const Vec3 w_rel = w_i - w_j;
    const double w_len = norm(w_rel);
    if (w_len > 0) {
      const Vec3 w_hat = (1.0 / w_len) * w_rel;
      const double torque = law.rolling_friction * std::fabs(F_n);
      const Vec3 t_i = -(torque * g.lever_i_m) * w_hat;
      const Vec3 t_j = (torque * g.lever_j_m) * w_hat;
      out.torque_i += t_i;
      out.torque_j += t_j;
      p.rolling -= (dot(t_i, w_i) + dot(t_j, w_j)) * dt;
    }
  }
  out.force_i = force;
  return out;
}

}  // namespace rheomap
