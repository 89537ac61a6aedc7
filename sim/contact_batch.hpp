#pragma once
// Contacts gathered into a batch (structure of arrays) and put through the contact law kLanes at a
// time. The caller applies what comes back, and the releases of springs it queued between the
// contacts, in the order it queued them: every force and energy sum is the one-by-one sum, bit for bit.
#include <cstddef>
#include <cstring>

#include "contact_law.hpp"

namespace rheomap {

struct ContactBatch {
  // A multiple of kLanes; a lane is loaded long after its scalar stores, so they have left the
  // store buffer (a wide load of fresh narrow stores stalls).
  static constexpr int kCapacity = 32;
  enum In { kNx, kNy, kNz, kOverlap, kRstar, kMstar, kLeverI, kLeverJ, kVx, kVy, kVz, kHx, kHy, kHz,
            kWix, kWiy, kWiz, kWjx, kWjy, kWjz, kXix, kXiy, kXiz, kStiff, kFx, kFy, kFz, kPending,
            kSliding, kInputs };
  enum Out { kForceX, kForceY, kForceZ, kTorqueIx, kTorqueIy, kTorqueIz, kTorqueJx, kTorqueJy, kTorqueJz,
             kElastic, kNormalDamping, kLateSliding, kLateTangential, kStiffening, kSlidingJ,
             kTangentialDamping, kRollingJ, kOutXix, kOutXiy, kOutXiz, kOutStiff, kOutFx, kOutFy, kOutFz,
             kOutPending, kOutSliding, kOutputs };

  alignas(32) double in[kInputs][kCapacity] = {};
  alignas(32) double out[kOutputs][kCapacity] = {};
  std::size_t who_i[kCapacity] = {}, who_j[kCapacity] = {};  // j: the partner, or the wall
  TangentialSpring* spring[kCapacity] = {};
  int count = 0;
  // Springs to release, each before contact released_before[r] of this batch.
  TangentialSpring* released[kCapacity] = {};
  int released_before[kCapacity] = {};
  int n_released = 0;

  bool full() const { return count == kCapacity || n_released == kCapacity; }

  void put(std::size_t i, std::size_t j, const ContactGeometry<double>& g, Vec3 v_rel, Vec3 v_half, Vec3 w_i,
           Vec3 w_j, TangentialSpring* s) {
    const int c = count++;
    who_i[c] = i, who_j[c] = j, spring[c] = s;
    auto put3 = [&](int f, Vec3 v) { in[f][c] = v.x, in[f + 1][c] = v.y, in[f + 2][c] = v.z; };
    put3(kNx, g.n), in[kOverlap][c] = g.overlap_m, in[kRstar][c] = g.R_star_m, in[kMstar][c] = g.m_star_kg;
    in[kLeverI][c] = g.lever_i_m, in[kLeverJ][c] = g.lever_j_m;
    put3(kVx, v_rel), put3(kHx, v_half), put3(kWix, w_i), put3(kWjx, w_j);
    if (s) {
      put3(kXix, s->xi), in[kStiff][c] = s->stiffness, put3(kFx, s->force);
      in[kPending][c] = s->pending_J, in[kSliding][c] = s->sliding ? 1.0 : 0.0;
    }
  }
  void release_next(TangentialSpring* s) {
    released[n_released] = s;
    released_before[n_released++] = count;
  }

  template <bool Tangential, bool Rolling>
  void run(const ContactLaw& law, double dt) {
    auto load = [&](int f, int c) {
      Lanes v;
      std::memcpy(&v, &in[f][c], sizeof v);
      return v;
    };
    auto load3 = [&](int f, int c) { return Vec3T<Lanes>{load(f, c), load(f + 1, c), load(f + 2, c)}; };
    auto store = [&](int f, int c, Lanes v) { std::memcpy(&out[f][c], &v, sizeof v); };
    auto store3 = [&](int f, int c, Vec3T<Lanes> v) { store(f, c, v.x), store(f + 1, c, v.y), store(f + 2, c, v.z); };
    for (int c = 0; c < count; c += kLanes) {  // lanes past count hold old, finite values: harmless
      const ContactGeometry<Lanes> g{load3(kNx, c), load(kOverlap, c), load(kRstar, c), load(kMstar, c),
                                     load(kLeverI, c), load(kLeverJ, c)};
      SpringState<Lanes> s{};
      if constexpr (Tangential)
        s = {load3(kXix, c), load(kStiff, c), load3(kFx, c), load(kPending, c), load(kSliding, c)};
      ContactPower<Lanes> p{};
      const ContactOutput<Lanes> o = hertz_mindlin<Tangential, Rolling>(
          law, g, load3(kVx, c), load3(kHx, c), load3(kWix, c), load3(kWjx, c), s, dt, p);
      store3(kForceX, c, o.force_i), store3(kTorqueIx, c, o.torque_i), store3(kTorqueJx, c, o.torque_j);
      store(kElastic, c, o.elastic_J), store(kNormalDamping, c, p.normal_damping);
      if constexpr (Tangential) {
        store(kLateSliding, c, p.late_sliding), store(kLateTangential, c, p.late_tangential);
        store(kStiffening, c, p.stiffening), store(kSlidingJ, c, p.sliding);
        store(kTangentialDamping, c, p.tangential_damping);
        store3(kOutXix, c, s.xi), store(kOutStiff, c, s.stiffness), store3(kOutFx, c, s.force);
        store(kOutPending, c, s.pending_J), store(kOutSliding, c, s.sliding);
      }
      if constexpr (Rolling) store(kRollingJ, c, p.rolling);
    }
  }

  Vec3 out3(int f, int c) const { return {out[f][c], out[f + 1][c], out[f + 2][c]}; }
  void spring_back(int c) const {
    TangentialSpring& s = *spring[c];
    s.xi = out3(kOutXix, c), s.stiffness = out[kOutStiff][c], s.force = out3(kOutFx, c);
    s.pending_J = out[kOutPending][c], s.sliding = out[kOutSliding][c] != 0;
  }
  // The energy channels of contact c, added in the order the one-by-one law added them.
  template <bool Tangential, bool Rolling>
  void add_power(int c, ContactPower<double>& sum) const {
    sum.normal_damping += out[kNormalDamping][c];
    if constexpr (Tangential) {
      sum.sliding += out[kLateSliding][c];
      sum.tangential_damping += out[kLateTangential][c];
      sum.stiffening += out[kStiffening][c];
      sum.sliding += out[kSlidingJ][c];
      sum.tangential_damping += out[kTangentialDamping][c];
    }
    if constexpr (Rolling) sum.rolling -= out[kRollingJ][c];
  }

  // Runs the batch, then apply(c) for each contact with the queued releases between, and empties it.
  template <bool Tangential, bool Rolling, class Apply, class Release>
  void flush(const ContactLaw& law, double dt, Apply&& apply, Release&& release) {
    if (count > 0) run<Tangential, Rolling>(law, dt);
    int r = 0;
    for (int c = 0; c < count; ++c) {
      for (; r < n_released && released_before[r] == c; ++r) release(*released[r]);
      apply(c);
    }
    for (; r < n_released; ++r) release(*released[r]);
    count = 0, n_released = 0;
  }
};

}  // namespace rheomap
