#pragma once
// From two bodies to their contact: normal, overlap, effective radius and mass, levers, and the
// relative velocity of the contact points at t and at t - dt/2. A sphere's partner is another sphere
// or a wall (a plane of infinite radius and mass that moves with the box and does not turn). Written
// for T = double or Lanes, like the law, with the scalar code's operations in its order.
#include "sim/contact_law.hpp"

namespace rheomap {

// Everything the law takes, and what the run watches (the impact speed, the overlap over d).
template <class T>
struct ContactKinematics {
  ContactGeometry<T> g;
  Vec3T<T> v_rel, v_half, w_i, w_j;
  T impact_m_s, overlap_over_d;
};

// The motion of one body: velocity and spin at t (predicted), and at t - dt/2 (leapfrog).
template <class T>
struct BodyMotion {
  Vec3T<T> v, w, v_half, w_half;
};

// Sphere i and sphere j, d = x_i - x_j (touching: |d| < r_i + r_j).
template <bool Tangential, bool Rolling, class T>
[[gnu::always_inline]] inline ContactKinematics<T> sphere_pair(Vec3T<T> d, T r_i, T r_j, T inv_m_i, T inv_m_j,
                                                               const BodyMotion<T>& a, const BodyMotion<T>& b) {
  constexpr bool Rotation = Tangential || Rolling;
  ContactKinematics<T> k{};
  const T rs = r_i + r_j;
  const T dist = lane_sqrt(norm2(d));
  const Vec3T<T> n = (1.0 / dist) * d;
  const T delta = rs - dist;
  k.g = {n, delta, r_i * r_j / rs, 1.0 / (inv_m_i + inv_m_j), r_i - 0.5 * delta, r_j - 0.5 * delta};
  if constexpr (Rotation) k.w_i = a.w, k.w_j = b.w;
  k.v_rel = a.v - b.v;
  if constexpr (Rotation) k.v_rel += cross(a.w, (-k.g.lever_i_m) * n) - cross(b.w, k.g.lever_j_m * n);
  if constexpr (Tangential)
    k.v_half = a.v_half - b.v_half + cross(a.w_half, (-k.g.lever_i_m) * n) - cross(b.w_half, k.g.lever_j_m * n);
  k.impact_m_s = -dot(k.v_rel, n);
  k.overlap_over_d = delta / (2 * select(r_i < r_j, r_i, r_j));
  return k;
}

// Sphere i on a wall of inward normal n, overlap delta; the wall moves at v_wall (v_wall_half at t - dt/2).
template <bool Tangential, bool Rolling, class T>
[[gnu::always_inline]] inline ContactKinematics<T> sphere_wall(Vec3T<T> n, T delta, T r_i, T m_i, const BodyMotion<T>& a,
                                                               Vec3T<T> v_wall, Vec3T<T> v_wall_half) {
  constexpr bool Rotation = Tangential || Rolling;
  ContactKinematics<T> k{};
  const T zero{};
  k.g = {n, delta, r_i, m_i, r_i - delta, zero};
  if constexpr (Rotation) k.w_i = a.w;
  k.v_rel = a.v - v_wall;
  if constexpr (Rotation) k.v_rel += cross(a.w, (-k.g.lever_i_m) * n);
  if constexpr (Tangential) k.v_half = a.v_half - v_wall_half + cross(a.w_half, (-k.g.lever_i_m) * n);
  k.impact_m_s = -dot(k.v_rel, n);
  k.overlap_over_d = delta / (2 * r_i);
  return k;
}

}  // namespace rheomap
