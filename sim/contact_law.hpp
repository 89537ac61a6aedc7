#pragma once
// The contact law of rheomap: Hertz's normal spring with restitution damping, Mindlin's tangential
// spring capped by Coulomb friction, and constant-directional-torque rolling friction, composed at
// compile time from the sub-laws in contact/ (as LIGGGHTS composes ContactModel<...>).
#include <type_traits>

#include "sim/contact/cdt_rolling.hpp"
#include "sim/contact/contact_model.hpp"
#include "sim/contact/mindlin_tangential.hpp"
#include "sim/contact/normal_hertz.hpp"
#include "sim/contact/restitution_damping.hpp"

namespace rheomap {

ContactLaw make_contact_law(double E_star_pa, double G_star_pa, double restitution, double friction, double rolling_friction);

// Rotation off (no friction of either kind) drops the tangential and rolling sub-laws.
template <bool Tangential, bool Rolling>
using HertzMindlin = ContactModel<NormalHertz, RestitutionDamping,
                                  std::conditional_t<Tangential, MindlinTangential<RestitutionDamping>, NoTangential>,
                                  std::conditional_t<Rolling, CdtRolling, NoRolling>>;

// spring: the tangential history, updated in place; p: this contact's energy channels.
template <bool Tangential, bool Rolling, class T>
[[gnu::always_inline]] inline ContactOutput<T> hertz_mindlin(const ContactLaw& law, const ContactGeometry<T>& g, Vec3T<T> v_rel,
                                                             Vec3T<T> v_half, Vec3T<T> w_i, Vec3T<T> w_j, SpringState<T>& spring,
                                                             double dt, ContactPower<T>& p) {
  return HertzMindlin<Tangential, Rolling>::apply(law, g, ContactMotion<T>{v_rel, v_half, w_i, w_j}, spring, dt, p);
}

}  // namespace rheomap
