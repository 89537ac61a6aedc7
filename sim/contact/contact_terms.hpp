#pragma once
// What every sub-law of the contact reads and writes: the law's constants, the contact's geometry,
// its tangential history, its energy channels and its output. T = double (one contact) or
// T = Lanes (kLanes contacts, lanes.hpp): the sub-laws have no branches, only selects, and each
// lane does the scalar operations in the scalar order.
#include "sim/lanes.hpp"
#include "sim/vec3.hpp"

namespace rheomap {

// Constants of one kind of contact (a material pair), fixed for a run.
struct ContactLaw {
  double E_star_pa = 0;         // effective Young's modulus (already stiffness-scaled)
  double G_star_pa = 0;         // effective shear modulus
  double damping_ratio = 0;     // -2 sqrt(5/6) beta, beta = ln e / sqrt(ln^2 e + pi^2); >= 0
  double friction = 0;          // Coulomb mu_s
  double rolling_friction = 0;  // mu_r
};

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

// The relative motion at the contact: v_rel the velocity at t (predicted) of i's contact point
// minus j's; v_half the same from the leapfrog velocities of the last step; w_i, w_j angular
// velocities at t (0 for a wall).
template <class T>
struct ContactMotion {
  Vec3T<T> v_rel, v_half, w_i, w_j;
};

// The tangential history of one contact: the spring (at half steps) and the stiffness it had. Stored
// as SpringState<double> (TangentialSpring) and read and rewritten by the law as it is stored.
template <class T>
struct SpringState {
  Vec3T<T> xi;
  T stiffness{};   // S_t of the last step, to book the energy of stiffening exactly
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

// The normal part, as the tangential and rolling sub-laws read it.
template <class T>
struct NormalContact {
  T sqrt_Rd;  // sqrt(R* delta), shared by the normal and tangential stiffnesses
  T v_n;      // normal relative speed
  T force;    // F_n, elastic plus damping (signed)
};

}  // namespace rheomap
