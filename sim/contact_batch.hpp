#pragma once
// Contacts gathered into a batch (structure of arrays) and put through the kinematics and the law
// kLanes at a time. The caller applies what comes back, and the releases of springs it queued
// between the contacts, in the order it queued them: every force and energy sum is the one-by-one
// sum, bit for bit.
#include <cstddef>
#include <cstring>

#include "sim/contact_kinematics.hpp"

namespace rheomap {

enum class Partner { sphere, wall };

struct ContactBatch {
  // A multiple of kLanes; a lane is loaded long after its scalar stores, so they have left the
  // store buffer (a wide load of fresh narrow stores stalls).
  static constexpr int kCapacity = 32;
  // Inputs. The geometry slots: a sphere pair's d = x_i - x_j, r_i, r_j, 1/m_i, 1/m_j; a wall's
  // normal, overlap, r_i, m_i. Then the motions of i and of j (a sphere partner only), the spring.
  enum In {
    kG0,
    kG1,
    kG2,
    kG3,
    kG4,
    kG5,
    kG6,
    kVi,
    kWi = kVi + 3,
    kHvi = kWi + 3,
    kHwi = kHvi + 3,
    kVj = kHwi + 3,
    kWj = kVj + 3,
    kHvj = kWj + 3,
    kHwj = kHvj + 3,
    kXi = kHwj + 3,
    kStiff = kXi + 3,
    kF,
    kPending = kF + 3,
    kSliding,
    kInputs
  };
  enum Out {
    kForce,
    kTorqueI = kForce + 3,
    kTorqueJ = kTorqueI + 3,
    kElastic = kTorqueJ + 3,
    kNormalDamping,
    kLateSliding,
    kLateTangential,
    kStiffening,
    kSlidingJ,
    kTangentialDamping,
    kRollingI,
    kRollingJ = kRollingI + 3,
    kImpact = kRollingJ + 3,
    kOverlapOverD,
    kOutXi,
    kOutStiff = kOutXi + 3,
    kOutF,
    kOutPending = kOutF + 3,
    kOutSliding,
    kOutputs
  };

  alignas(32) double in[kInputs][kCapacity] = {};
  alignas(32) double out[kOutputs][kCapacity] = {};
  std::size_t who_i[kCapacity] = {}, who_j[kCapacity] = {};  // j: the partner sphere, or the wall
  TangentialSpring* spring[kCapacity] = {};
  int count = 0;
  // Springs to release, each before contact released_before[r] of this batch.
  TangentialSpring* released[kCapacity] = {};
  int released_before[kCapacity] = {};
  int n_released = 0;

  bool full() const { return count == kCapacity || n_released == kCapacity; }

  template <bool Tangential, bool Rolling>
  void put_sphere(std::size_t i, std::size_t j, Vec3 d, double r_i, double r_j, double inv_m_i, double inv_m_j,
                  const BodyMotion<double>& a, const BodyMotion<double>& b, TangentialSpring* s) {
    const int c = start(i, j, s);
    put3(kG0, c, d), in[kG3][c] = r_i, in[kG4][c] = r_j, in[kG5][c] = inv_m_i, in[kG6][c] = inv_m_j;
    put_motion<Tangential, Rolling>(kVi, c, a);
    put_motion<Tangential, Rolling>(kVj, c, b);
    if constexpr (Tangential) put_spring(c, *s);
  }
  template <bool Tangential, bool Rolling>
  void put_wall(std::size_t i, std::size_t wall, Vec3 n, double delta, double r_i, double m_i, const BodyMotion<double>& a,
                TangentialSpring* s) {
    const int c = start(i, wall, s);
    put3(kG0, c, n), in[kG3][c] = delta, in[kG4][c] = r_i, in[kG5][c] = m_i;
    put_motion<Tangential, Rolling>(kVi, c, a);
    if constexpr (Tangential) put_spring(c, *s);
  }
  void release_next(TangentialSpring* s) {
    released[n_released] = s;
    released_before[n_released++] = count;
  }

  // The walls move at v_wall now and moved at v_wall_half over the last step (unused for spheres).
  template <bool Tangential, bool Rolling, Partner P>
  void run(const ContactLaw& law, double dt, Vec3 v_wall = {}, Vec3 v_wall_half = {}) {
    constexpr bool Rotation = Tangential || Rolling;
    const Vec3T<Lanes> vw = splat(v_wall), vwh = splat(v_wall_half);
    for (int c = 0; c < count; c += kLanes) {  // lanes past count hold old, finite values: harmless
      BodyMotion<Lanes> a;
      a.v = load3(kVi, c);
      if constexpr (Rotation) a.w = load3(kWi, c);
      if constexpr (Tangential) a.v_half = load3(kHvi, c), a.w_half = load3(kHwi, c);
      ContactKinematics<Lanes> k;
      if constexpr (P == Partner::sphere) {
        BodyMotion<Lanes> b;
        b.v = load3(kVj, c);
        if constexpr (Rotation) b.w = load3(kWj, c);
        if constexpr (Tangential) b.v_half = load3(kHvj, c), b.w_half = load3(kHwj, c);
        k = sphere_pair<Tangential, Rolling>(load3(kG0, c), load(kG3, c), load(kG4, c), load(kG5, c), load(kG6, c), a, b);
      } else {
        k = sphere_wall<Tangential, Rolling>(load3(kG0, c), load(kG3, c), load(kG4, c), load(kG5, c), a, vw, vwh);
      }
      SpringState<Lanes> s{};
      if constexpr (Tangential) s = {load3(kXi, c), load(kStiff, c), load3(kF, c), load(kPending, c), load(kSliding, c)};
      ContactPower<Lanes> p{};
      const ContactOutput<Lanes> o = hertz_mindlin<Tangential, Rolling>(law, k.g, k.v_rel, k.v_half, k.w_i, k.w_j, s, dt, p);
      store3(kForce, c, o.force_i), store3(kTorqueI, c, o.torque_i);
      if constexpr (P == Partner::sphere) store3(kTorqueJ, c, o.torque_j);  // a wall takes no torque
      store(kElastic, c, o.elastic_J), store(kNormalDamping, c, p.normal_damping);
      store(kImpact, c, k.impact_m_s), store(kOverlapOverD, c, k.overlap_over_d);
      if constexpr (Tangential) {
        store(kLateSliding, c, p.late_sliding), store(kLateTangential, c, p.late_tangential);
        store(kStiffening, c, p.stiffening), store(kSlidingJ, c, p.sliding);
        store(kTangentialDamping, c, p.tangential_damping);
        store3(kOutXi, c, s.xi), store(kOutStiff, c, s.stiffness), store3(kOutF, c, s.force);
        store(kOutPending, c, s.pending_J), store(kOutSliding, c, s.sliding);
      }
      if constexpr (Rolling) store3(kRollingI, c, o.rolling_i);
      if constexpr (Rolling && P == Partner::sphere) store3(kRollingJ, c, o.rolling_j);
    }
  }

  Vec3 out3(int f, int c) const { return {out[f][c], out[f + 1][c], out[f + 2][c]}; }
  void spring_back(int c) const {
    TangentialSpring& s = *spring[c];
    s.xi = out3(kOutXi, c), s.stiffness = out[kOutStiff][c], s.force = out3(kOutF, c);
    s.pending_J = out[kOutPending][c], s.sliding = out[kOutSliding][c];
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
  }

  // Runs the batch, then apply(c) for each contact with the queued releases between, and empties it.
  template <bool Tangential, bool Rolling, Partner P, class Apply, class Release>
  void flush(const ContactLaw& law, double dt, Apply&& apply, Release&& release, Vec3 v_wall = {}, Vec3 v_wall_half = {}) {
    if (count > 0) run<Tangential, Rolling, P>(law, dt, v_wall, v_wall_half);
    int r = 0;
    for (int c = 0; c < count; ++c) {
      for (; r < n_released && released_before[r] == c; ++r) release(*released[r]);
      apply(c);
    }
    for (; r < n_released; ++r) release(*released[r]);
    count = 0, n_released = 0;
  }

 private:
  int start(std::size_t i, std::size_t j, TangentialSpring* s) {
    const int c = count++;
    who_i[c] = i, who_j[c] = j, spring[c] = s;
    return c;
  }
  void put3(int f, int c, Vec3 v) { in[f][c] = v.x, in[f + 1][c] = v.y, in[f + 2][c] = v.z; }
  template <bool Tangential, bool Rolling>
  void put_motion(int f, int c, const BodyMotion<double>& m) {
    put3(f, c, m.v);
    if constexpr (Tangential || Rolling) put3(f + 3, c, m.w);
    if constexpr (Tangential) put3(f + 6, c, m.v_half), put3(f + 9, c, m.w_half);
  }
  void put_spring(int c, const TangentialSpring& s) {
    put3(kXi, c, s.xi), in[kStiff][c] = s.stiffness, put3(kF, c, s.force);
    in[kPending][c] = s.pending_J, in[kSliding][c] = s.sliding;
  }
  static Vec3T<Lanes> splat(Vec3 v) { return {lane_splat(v.x), lane_splat(v.y), lane_splat(v.z)}; }
  Lanes load(int f, int c) const {
    Lanes v;
    std::memcpy(&v, &in[f][c], sizeof v);
    return v;
  }
  Vec3T<Lanes> load3(int f, int c) const { return {load(f, c), load(f + 1, c), load(f + 2, c)}; }
  void store(int f, int c, Lanes v) { std::memcpy(&out[f][c], &v, sizeof v); }
  void store3(int f, int c, Vec3T<Lanes> v) { store(f, c, v.x), store(f + 1, c, v.y), store(f + 2, c, v.z); }
};

}  // namespace rheomap
