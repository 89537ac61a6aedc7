// The batched contact law: contacts put through it kLanes at a time get exactly the bits the scalar
// law gives them one by one, and the caller sees contacts and spring releases in the order it queued them.
#include "sim/contact_batch.hpp"

#include <cstring>
#include <random>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "sim/contact_kinematics.hpp"

namespace rheomap {
namespace {

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

// One contact as the force loop sees it: two spheres (or a sphere and a wall) and a spring.
struct Case {
  bool wall = false;
  Vec3 d;  // x_i - x_j; for a wall, its normal
  double r_i = 1e-3, r_j = 1e-3, inv_m_i = 1 / 3.3e-5, inv_m_j = 1 / 3.3e-5, wall_overlap = 0;
  BodyMotion<double> a, b;
  TangentialSpring spring;
};

// Contacts of every kind the law branches on: fresh springs (xi = 0), stuck and sliding ones, no
// spin (the rolling term off), wall partners.
std::vector<Case> random_cases(int n, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-1, 1), pos(0.1, 1);
  auto vec = [&](double s) { return Vec3{s * u(rng), s * u(rng), s * u(rng)}; };
  auto motion = [&](double v, bool spin) {
    BodyMotion<double> m;
    m.v = vec(v);
    if (spin) m.w = vec(50);
    m.v_half = m.v + vec(1e-3), m.w_half = m.w + vec(1e-1);
    return m;
  };
  std::vector<Case> cases;
  for (int c = 0; c < n; ++c) {
    Case k{};
    k.wall = c % 5 == 0;
    const Vec3 dir = vec(1);
    const double overlap = 1e-6 * pos(rng);
    if (k.wall) {
      k.d = Vec3{0, 0, 1};
      k.wall_overlap = overlap;
    } else {
      k.r_j = c % 2 ? 1e-3 : 0.8e-3;
      k.inv_m_j = c % 2 ? k.inv_m_i : 1.9 * k.inv_m_i;
      k.d = ((k.r_i + k.r_j - overlap) / norm(dir)) * dir;
    }
    k.a = motion(c % 3 == 0 ? 2.0 : 0.01, c % 4 != 0);  // fast tangential motion slides
    k.b = motion(0.01, c % 4 != 0);
    if (c % 6 != 0) {  // an existing spring; every sixth is fresh
      k.spring.xi = vec(1e-7);
      k.spring.stiffness = 1e4 * pos(rng);
      k.spring.force = vec(1e-3);
      k.spring.pending_J = 1e-12 * u(rng);
      k.spring.sliding = c % 7 == 0 ? 1.0 : 0.0;
    }
    cases.push_back(k);
  }
  return cases;
}

const Vec3 kWallV{0, 0, 0.3}, kWallVHalf{0, 0, 0.29};

void put(ContactBatch& batch, const Case& k, std::size_t c, TangentialSpring* s) {
  if (k.wall)
    batch.put_wall<true, true>(c, 4, k.d, k.wall_overlap, k.r_i, 1 / k.inv_m_i, k.a, s);
  else
    batch.put_sphere<true, true>(c, c + 1, k.d, k.r_i, k.r_j, k.inv_m_i, k.inv_m_j, k.a, k.b, s);
}

TEST(ContactBatch, LanesGiveTheScalarCodesBitsForEveryContact) {
  const ContactLaw law = make_contact_law(2.2e8, 8.4e7, 0.92, 0.3, 0.01);
  const double dt = 1e-6;
  const int n = 29;  // not a multiple of kLanes: the last lanes of a batch hold old values
  const std::vector<Case> cases = random_cases(n, 7);
  std::vector<TangentialSpring> batched(n);
  for (int c = 0; c < n; ++c) batched[c] = cases[c].spring;
  int applied = 0, slid = 0, stuck = 0, spinning = 0, walls = 0;
  auto check = [&](ContactBatch& batch, int which, int c) {  // case `which` in slot c
    const Case& k = cases[which];
    TangentialSpring s = k.spring;
    ContactPower<double> p{};
    const ContactKinematics<double> m =
        k.wall ? sphere_wall<true, true>(k.d, k.wall_overlap, k.r_i, 1 / k.inv_m_i, k.a, kWallV, kWallVHalf)
               : sphere_pair<true, true>(k.d, k.r_i, k.r_j, k.inv_m_i, k.inv_m_j, k.a, k.b);
    const ContactOutput<double> o = hertz_mindlin<true, true>(law, m.g, m.v_rel, m.v_half, m.w_i, m.w_j, s, dt, p);
    batch.spring_back(c);
    const TangentialSpring& b = batched[which];
    using B = ContactBatch;
    const double lane[] = {batch.out3(B::kForce, c).x,
                           batch.out3(B::kForce, c).y,
                           batch.out3(B::kForce, c).z,
                           batch.out3(B::kTorqueI, c).x,
                           batch.out3(B::kTorqueI, c).y,
                           batch.out3(B::kTorqueI, c).z,
                           batch.out3(B::kTorqueJ, c).x,
                           batch.out3(B::kTorqueJ, c).y,
                           batch.out3(B::kTorqueJ, c).z,
                           batch.out[B::kElastic][c],
                           batch.out[B::kNormalDamping][c],
                           batch.out[B::kLateSliding][c],
                           batch.out[B::kLateTangential][c],
                           batch.out[B::kStiffening][c],
                           batch.out[B::kSlidingJ][c],
                           batch.out[B::kTangentialDamping][c],
                           batch.out3(B::kRollingI, c).x,
                           batch.out3(B::kRollingI, c).y,
                           batch.out3(B::kRollingI, c).z,
                           batch.out3(B::kRollingJ, c).x,
                           batch.out3(B::kRollingJ, c).y,
                           batch.out3(B::kRollingJ, c).z,
                           batch.out[B::kImpact][c],
                           batch.out[B::kOverlapOverD][c],
                           b.xi.x,
                           b.xi.y,
                           b.xi.z,
                           b.stiffness,
                           b.force.x,
                           b.force.y,
                           b.force.z,
                           b.pending_J,
                           b.sliding};
    const double one[] = {o.force_i.x,
                          o.force_i.y,
                          o.force_i.z,
                          o.torque_i.x,
                          o.torque_i.y,
                          o.torque_i.z,
                          o.torque_j.x,
                          o.torque_j.y,
                          o.torque_j.z,
                          o.elastic_J,
                          p.normal_damping,
                          p.late_sliding,
                          p.late_tangential,
                          p.stiffening,
                          p.sliding,
                          p.tangential_damping,
                          o.rolling_i.x,
                          o.rolling_i.y,
                          o.rolling_i.z,
                          o.rolling_j.x,
                          o.rolling_j.y,
                          o.rolling_j.z,
                          m.impact_m_s,
                          m.overlap_over_d,
                          s.xi.x,
                          s.xi.y,
                          s.xi.z,
                          s.stiffness,
                          s.force.x,
                          s.force.y,
                          s.force.z,
                          s.pending_J,
                          s.sliding};
    // A wall batch does not store the partner's torques (a wall takes none): the law gives it none.
    auto partner_field = [](std::size_t f) { return (f >= 6 && f < 9) || (f >= 19 && f < 22); };
    for (std::size_t f = 0; f < std::size(one); ++f) {
      if (k.wall && partner_field(f)) {
        EXPECT_EQ(one[f], 0.0) << "contact " << which << " field " << f;
        continue;
      }
      EXPECT_TRUE(same_bits(lane[f], one[f])) << "contact " << which << " field " << f << ": " << lane[f] << " vs " << one[f];
    }
    ++applied;
    (s.sliding != 0 ? slid : stuck)++;
    if (norm2(o.rolling_i) != 0) ++spinning;
    if (k.wall) ++walls;
  };
  // Walls and sphere pairs go through separate batches, as in the force loop.
  for (const bool wall : {false, true}) {
    ContactBatch batch;
    std::vector<int> index;
    for (int c = 0; c < n; ++c)
      if (cases[c].wall == wall) put(batch, cases[c], index.size(), &batched[c]), index.push_back(c);
    auto apply = [&](int c) { check(batch, index[c], c); };
    if (wall)
      batch.flush<true, true, Partner::wall>(
          law, dt, apply, [](TangentialSpring&) {}, kWallV, kWallVHalf);
    else
      batch.flush<true, true, Partner::sphere>(law, dt, apply, [](TangentialSpring&) {});
  }
  EXPECT_EQ(applied, n);
  // The cases reach both branches of the Coulomb cap and of the rolling term, and both partners.
  EXPECT_GT(slid, 0);
  EXPECT_GT(stuck, 0);
  EXPECT_GT(spinning, 0);
  EXPECT_LT(spinning, n);
  EXPECT_GT(walls, 0);
}

TEST(ContactBatch, ContactsAndReleasesComeBackInTheOrderQueued) {
  const ContactLaw law = make_contact_law(2.2e8, 8.4e7, 0.92, 0.3, 0.01);
  std::vector<Case> cases = random_cases(6, 3);
  std::vector<TangentialSpring> springs(10);
  ContactBatch batch;
  std::string queued, seen;
  auto contact = [&](int c) {
    put(batch, cases[c], c, &springs[c]);
    queued += 'c' + std::to_string(c);
  };
  auto release = [&](int r) {
    batch.release_next(&springs[r]);
    queued += 'r' + std::to_string(r);
  };
  release(9), contact(0), contact(1), release(8), release(7), contact(2), release(6);
  batch.flush<true, true, Partner::sphere>(
      law, 1e-6, [&](int c) { seen += 'c' + std::to_string(c); },
      [&](TangentialSpring& s) { seen += 'r' + std::to_string(&s - springs.data()); });
  EXPECT_EQ(seen, queued);
  EXPECT_EQ(batch.count, 0);
  EXPECT_EQ(batch.n_released, 0);
}

}  // namespace
}  // namespace rheomap
