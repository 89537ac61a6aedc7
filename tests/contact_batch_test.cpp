// The batched contact law: contacts put through it kLanes at a time get exactly the bits the scalar
// law gives them one by one, and the caller sees contacts and spring releases in the order it queued them.
#include <gtest/gtest.h>

#include <cstring>
#include <random>
#include <string>
#include <vector>

#include "contact_batch.hpp"

namespace rheomap {
namespace {

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

struct Case {
  ContactGeometry<double> g;
  Vec3 v_rel, v_half, w_i, w_j;
  TangentialSpring spring;
};

// Contacts of every kind the law branches on: fresh springs (xi = 0), stuck and sliding ones, no
// spin (the rolling term off), a wall partner (lever_j = 0, no spin).
std::vector<Case> random_cases(int n, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-1, 1), pos(0.1, 1);
  auto vec = [&](double s) { return Vec3{s * u(rng), s * u(rng), s * u(rng)}; };
  std::vector<Case> cases;
  for (int c = 0; c < n; ++c) {
    Case k{};
    Vec3 n3 = vec(1);
    const double len = norm(n3);
    k.g.n = (1.0 / len) * n3;
    k.g.overlap_m = 1e-6 * pos(rng);
    k.g.R_star_m = 5e-4;
    k.g.m_star_kg = 1.6e-5;
    k.g.lever_i_m = 1e-3 - 0.5 * k.g.overlap_m;
    k.g.lever_j_m = c % 5 == 0 ? 0.0 : 1e-3 - 0.5 * k.g.overlap_m;
    k.v_rel = vec(c % 3 == 0 ? 2.0 : 0.01);  // fast tangential motion slides
    k.v_half = k.v_rel + vec(1e-3);
    k.w_i = c % 4 == 0 ? Vec3{} : vec(50);
    k.w_j = (c % 4 == 0 || k.g.lever_j_m == 0) ? Vec3{} : vec(50);
    if (c % 6 != 0) {  // an existing spring; every sixth is fresh
      k.spring.xi = vec(1e-7);
      k.spring.stiffness = 1e4 * pos(rng);
      k.spring.force = vec(1e-3);
      k.spring.pending_J = 1e-12 * u(rng);
      k.spring.sliding = c % 7 == 0;
    }
    cases.push_back(k);
  }
  return cases;
}

SpringState<double> state(const TangentialSpring& s) {
  return {s.xi, s.stiffness, s.force, s.pending_J, s.sliding ? 1.0 : 0.0};
}

TEST(ContactBatch, LanesGiveTheScalarLawsBitsForEveryContact) {
  const ContactLaw law = make_contact_law(2.2e8, 8.4e7, 0.92, 0.3, 0.01);
  const double dt = 1e-6;
  const int n = 29;  // not a multiple of kLanes: the last lanes of the batch hold old values
  std::vector<Case> cases = random_cases(n, 7);
  std::vector<TangentialSpring> batched(n);
  ContactBatch batch;
  for (int c = 0; c < n; ++c) {
    batched[c] = cases[c].spring;
    batch.put(c, c, cases[c].g, cases[c].v_rel, cases[c].v_half, cases[c].w_i, cases[c].w_j, &batched[c]);
  }
  int applied = 0, slid = 0, stuck = 0, spinning = 0;
  batch.flush<true, true>(law, dt, [&](int c) {
    Case& k = cases[c];
    SpringState<double> s = state(k.spring);
    ContactPower<double> p{};
    const ContactOutput<double> o = hertz_mindlin<true, true>(law, k.g, k.v_rel, k.v_half, k.w_i, k.w_j, s, dt, p);
    batch.spring_back(c);
    const double lane[] = {batch.out3(ContactBatch::kForceX, c).x, batch.out3(ContactBatch::kForceX, c).y,
                           batch.out3(ContactBatch::kForceX, c).z, batch.out3(ContactBatch::kTorqueIx, c).x,
                           batch.out3(ContactBatch::kTorqueIx, c).y, batch.out3(ContactBatch::kTorqueIx, c).z,
                           batch.out3(ContactBatch::kTorqueJx, c).x, batch.out3(ContactBatch::kTorqueJx, c).y,
                           batch.out3(ContactBatch::kTorqueJx, c).z, batch.out[ContactBatch::kElastic][c],
                           batch.out[ContactBatch::kNormalDamping][c], batch.out[ContactBatch::kLateSliding][c],
                           batch.out[ContactBatch::kLateTangential][c], batch.out[ContactBatch::kStiffening][c],
                           batch.out[ContactBatch::kSlidingJ][c], batch.out[ContactBatch::kTangentialDamping][c],
                           batch.out[ContactBatch::kRollingJ][c], batched[c].xi.x, batched[c].xi.y, batched[c].xi.z,
                           batched[c].stiffness, batched[c].force.x, batched[c].force.y, batched[c].force.z,
                           batched[c].pending_J, batched[c].sliding ? 1.0 : 0.0};
    const double one[] = {o.force_i.x, o.force_i.y, o.force_i.z, o.torque_i.x, o.torque_i.y, o.torque_i.z,
                          o.torque_j.x, o.torque_j.y, o.torque_j.z, o.elastic_J, p.normal_damping,
                          p.late_sliding, p.late_tangential, p.stiffening, p.sliding, p.tangential_damping,
                          p.rolling, s.xi.x, s.xi.y, s.xi.z, s.stiffness, s.force.x, s.force.y, s.force.z,
                          s.pending_J, s.sliding};
    for (std::size_t f = 0; f < std::size(one); ++f)
      EXPECT_TRUE(same_bits(lane[f], one[f])) << "contact " << c << " field " << f << ": " << lane[f] << " vs " << one[f];
    ++applied;
    (s.sliding != 0 ? slid : stuck)++;
    if (p.rolling != 0) ++spinning;
  }, [](TangentialSpring&) {});
  EXPECT_EQ(applied, n);
  // The cases reach both branches of the Coulomb cap and of the rolling term.
  EXPECT_GT(slid, 0);
  EXPECT_GT(stuck, 0);
  EXPECT_GT(spinning, 0);
  EXPECT_LT(spinning, n);
}

TEST(ContactBatch, ContactsAndReleasesComeBackInTheOrderQueued) {
  const ContactLaw law = make_contact_law(2.2e8, 8.4e7, 0.92, 0.3, 0.01);
  std::vector<Case> cases = random_cases(6, 3);
  std::vector<TangentialSpring> springs(10);
  ContactBatch batch;
  std::string queued, seen;
  auto contact = [&](int c) {
    batch.put(c, c, cases[c].g, cases[c].v_rel, cases[c].v_half, cases[c].w_i, cases[c].w_j, &springs[c]);
    queued += 'c' + std::to_string(c);
  };
  auto release = [&](int r) {
    batch.release_next(&springs[r]);
    queued += 'r' + std::to_string(r);
  };
  release(9), contact(0), contact(1), release(8), release(7), contact(2), release(6);
  batch.flush<true, true>(law, 1e-6, [&](int c) { seen += 'c' + std::to_string(c); },
                          [&](TangentialSpring& s) { seen += 'r' + std::to_string(&s - springs.data()); });
  EXPECT_EQ(seen, queued);
  EXPECT_EQ(batch.count, 0);
  EXPECT_EQ(batch.n_released, 0);
}

}  // namespace
}  // namespace rheomap
