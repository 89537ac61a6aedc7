// Binary collisions against Hertz theory: contact time (e = 1) and restitution.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "test_support.hpp"

namespace rheomap::test {
namespace {

// Two steel spheres (d = 2 mm) head-on along x, no gravity, no friction.
std::string pair_scene(double e, double v_rel) {
  return "[container]\nsize_m = [0.04, 0.01, 0.01]\n[drive]\namplitude_m = 0.0\n"
         "[particles]\nfill = \"explicit\"\nmaterial = \"steel\"\n"
         "[[particles.explicit]]\nposition_m = [0.0185, 0.005, 0.005]\nvelocity_m_s = [" +
         std::to_string(v_rel / 2) + ", 0, 0]\ndiameter_m = 0.002\n"
         "[[particles.explicit]]\nposition_m = [0.0215, 0.005, 0.005]\nvelocity_m_s = [" +
         std::to_string(-v_rel / 2) + ", 0, 0]\ndiameter_m = 0.002\n"
         "[contact]\nrestitution = " + std::to_string(e) + "\nfriction = 0.0\nrolling_friction = 0.0\n"
         "[gravity]\ng_m_s2 = [0, 0, 0]\n[numerics]\nstiffness_scale = 1e-3\n";
}

// One steel sphere falling onto the Perspex floor at speed v, no gravity.
std::string wall_scene(double e, double v) {
  return "[container]\nsize_m = [0.01, 0.01, 0.01]\nwall_material = \"perspex\"\n[drive]\namplitude_m = 0.0\n"
         "[particles]\nfill = \"explicit\"\nmaterial = \"steel\"\n"
         "[[particles.explicit]]\nposition_m = [0.005, 0.005, 0.0015]\nvelocity_m_s = [0, 0, " +
         std::to_string(-v) + "]\ndiameter_m = 0.002\n[contact]\nrestitution = " + std::to_string(e) +
         "\nfriction = 0.0\nrolling_friction = 0.0\n[gravity]\ng_m_s2 = [0, 0, 0]\n[numerics]\nstiffness_scale = 1e-3\n";
}

struct Impact {
  double contact_time_s;
  double restitution;
};

// Runs until the contact has ended; contact start and end found by interpolating the gap's zero crossings.
Impact collide(const Scene& s, double v, bool wall) {
  System sys = system_for(s, v);
  auto gap = [&] {
    const auto& p = sys.p;
    if (wall) return p.z[0] - p.radius[0];
    return std::fabs(p.x[1] - p.x[0]) - p.radius[0] - p.radius[1];
  };
  auto approach = [&] {
    if (wall) return -sys.synced_velocity(0).z;
    const std::size_t a = slot_of(sys, 0), b = slot_of(sys, 1);
    return sys.synced_velocity(a).x - sys.synced_velocity(b).x;
  };
  double t_start = -1, t_end = -1, prev_gap = gap(), prev_t = sys.t_s;
  const double v_in = v;
  for (int step = 0; step < 10'000'000 && t_end < 0; ++step) {
    sys.step();
    const double g = gap();
    if (prev_gap > 0 && g <= 0) t_start = prev_t + (sys.t_s - prev_t) * prev_gap / (prev_gap - g);
    if (prev_gap <= 0 && g > 0 && t_start >= 0) t_end = prev_t + (sys.t_s - prev_t) * prev_gap / (prev_gap - g);
    prev_gap = g;
    prev_t = sys.t_s;
  }
  sys.forces_and_kick();  // synchronise velocities (no contact any more)
  return {t_end - t_start, -approach() / v_in};
}

double hertz_time(double m_star, double R_star, double E_star, double v) {
  return 2.87 * std::pow(m_star * m_star / (R_star * E_star * E_star * v), 0.2);
}

const double kMass = kSteelRho * std::numbers::pi / 6 * 8e-9;  // d = 2 mm

TEST(Collision, PairContactTimeIsHertzTime) {
  for (double v : {0.1, 1.0, 5.0}) {
    const Scene s = scene_from(pair_scene(1.0, v));
    const double E_star = 1e-3 * kSteelE / (2 * (1 - kSteelNu * kSteelNu));
    const double expected = hertz_time(kMass / 2, 0.5e-3, E_star, v);
    const Impact i = collide(s, v, false);
    EXPECT_NEAR(i.contact_time_s / expected, 1.0, 0.02) << "v = " << v;
    EXPECT_NEAR(i.restitution, 1.0, 1e-3) << "v = " << v;
  }
}

TEST(Collision, WallContactTimeIsHertzTime) {
  for (double v : {0.1, 1.0, 5.0}) {
    const Scene s = scene_from(wall_scene(1.0, v));
    const double E_star = 1e-3 / ((1 - kSteelNu * kSteelNu) / kSteelE + (1 - kPerspexNu * kPerspexNu) / kPerspexE);
    const double expected = hertz_time(kMass, 1e-3, E_star, v);
    const Impact i = collide(s, v, true);
    EXPECT_NEAR(i.contact_time_s / expected, 1.0, 0.02) << "v = " << v;
  }
}

TEST(Collision, RestitutionMatchesInput) {
  for (double e : {0.92, 0.5, 0.2})
    for (double v : {0.1, 1.0, 5.0}) {
      const Impact pair = collide(scene_from(pair_scene(e, v)), v, false);
      EXPECT_NEAR(pair.restitution / e, 1.0, 0.005) << "pair, e = " << e << ", v = " << v;
      const Impact wall = collide(scene_from(wall_scene(e, v)), v, true);
      EXPECT_NEAR(wall.restitution / e, 1.0, 0.005) << "wall, e = " << e << ", v = " << v;
    }
}

}  // namespace
}  // namespace rheomap::test
