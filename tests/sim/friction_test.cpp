// A sphere on the floor: sliding decelerates at mu g and ends rolling at 5/7 of the launch
// speed; rolling friction decelerates a rolling sphere at 5/7 mu_r g (mu_r r_lever / r).
#include <cmath>

#include <gtest/gtest.h>

#include "tests/sim/test_support.hpp"

namespace rheomap::test {
namespace {

constexpr double g = 9.81;

// Steel sphere (d = 2 mm) resting on the Perspex floor of a long box, launched along x.
Scene floor_scene(double v0, double spin_y, double mu, double mu_r) {
  char buf[1024];
  std::snprintf(buf, sizeof buf,
                "[container]\nsize_m = [0.5, 0.01, 0.01]\n[drive]\namplitude_m = 0.0\n[particles]\nfill = \"explicit\"\n"
                "[[particles.explicit]]\nposition_m = [0.01, 0.005, 0.001]\nvelocity_m_s = [%g, 0, 0]\n"
                "angular_velocity_rad_s = [0, %g, 0]\n"
                "[contact]\nrestitution = 0.92\nfriction = %g\nrolling_friction = %g\n",
                v0, spin_y, mu, mu_r);
  return scene_from(buf);
}

// Least-squares slope of y(x).
double slope(const std::vector<double>& x, const std::vector<double>& y) {
  double mx = 0, my = 0;
  for (std::size_t k = 0; k < x.size(); ++k) mx += x[k] / x.size(), my += y[k] / x.size();
  double sxy = 0, sxx = 0;
  for (std::size_t k = 0; k < x.size(); ++k) sxy += (x[k] - mx) * (y[k] - my), sxx += (x[k] - mx) * (x[k] - mx);
  return sxy / sxx;
}

TEST(Friction, SlidingSphereDeceleratesAtMuGAndEndsRollingAtFiveSevenths) {
  const double v0 = 0.5, mu = 0.3;
  const Scene s = floor_scene(v0, 0.0, mu, 0.0);
  System sys = system_for(s, drive_impact_speed_m_s(s));
  const double t_slide = 2 * v0 / (7 * mu * g);  // sliding ends when v = r omega
  std::vector<double> t, v;
  while (sys.t_s < 2 * t_slide) {
    sys.forces_and_kick();
    if (sys.t_s > 0.1 * t_slide && sys.t_s < 0.8 * t_slide) {
      t.push_back(sys.t_s);
      v.push_back(sys.synced_velocity(0).x);
    }
    sys.drift();
  }
  sys.forces_and_kick();
  EXPECT_NEAR(-slope(t, v) / (mu * g), 1.0, 0.01);
  EXPECT_NEAR(sys.synced_velocity(0).x / (5.0 / 7.0 * v0), 1.0, 0.01);
  // Rolling without slip at the end: v = r omega (omega_y > 0 rolls towards +x).
  EXPECT_NEAR(sys.synced_angular_velocity(0).y * sys.p.radius[0] / sys.synced_velocity(0).x, 1.0, 0.01);
}

TEST(Friction, RollingSphereDeceleratesAtFiveSeventhsMuRG) {
  const double v0 = 0.1, mu = 0.3, mu_r = 0.01, r = 0.001;
  const Scene s = floor_scene(v0, v0 / r, mu, mu_r);
  System sys = system_for(s, drive_impact_speed_m_s(s));
  std::vector<double> t, v;
  while (sys.t_s < 0.5) {
    sys.forces_and_kick();
    if (sys.t_s > 0.05) {
      t.push_back(sys.t_s);
      v.push_back(sys.synced_velocity(0).x);
    }
    sys.drift();
  }
  // Torque mu_r |F_n| r_lever with r_lever = r - delta; delta/r ~ 1e-3 here.
  EXPECT_NEAR(-slope(t, v) / (5.0 / 7.0 * mu_r * g), 1.0, 0.01);
}

}  // namespace
}  // namespace rheomap::test
