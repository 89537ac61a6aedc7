// Binary collisions against Hertz theory: contact time (e = 1) and restitution.
#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include "sim/stiffness_raise.hpp"
#include "tests/sim/test_support.hpp"

namespace rheomap::test {
namespace {

// Two steel spheres (d = 2 mm) head-on along x, no gravity, no friction.
std::string pair_scene(double e, double v_rel) {
  return "[container]\nsize_m = [0.04, 0.01, 0.01]\n[drive]\namplitude_m = 0.0\n"
         "[particles]\nfill = \"explicit\"\nmaterial = \"steel\"\n"
         "[[particles.explicit]]\nposition_m = [0.0185, 0.005, 0.005]\nvelocity_m_s = [" +
         std::to_string(v_rel / 2) +
         ", 0, 0]\ndiameter_m = 0.002\n"
         "[[particles.explicit]]\nposition_m = [0.0215, 0.005, 0.005]\nvelocity_m_s = [" +
         std::to_string(-v_rel / 2) +
         ", 0, 0]\ndiameter_m = 0.002\n"
         "[contact]\nrestitution = " +
         std::to_string(e) +
         "\nfriction = 0.0\nrolling_friction = 0.0\n"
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

namespace rheomap::test {
namespace {

// Largest wall overlap when a vertical column of k touching spheres lands on the floor at v.
double column_wall_overlap(int k, double v) {
  std::string t =
      "[container]\nsize_m = [0.01, 0.01, 0.06]\nwall_material = \"perspex\"\n[drive]\namplitude_m = 0.0\n"
      "[particles]\nfill = \"explicit\"\n";
  for (int i = 0; i < k; ++i) {
    char b[200];
    std::snprintf(b, sizeof b, "[[particles.explicit]]\nposition_m = [0.005, 0.005, %g]\nvelocity_m_s = [0, 0, %g]\n",
                  0.0011 + 0.002 * i, -v);
    t += b;
  }
  t += "[contact]\nrestitution = 0.92\nfriction = 0.3\nrolling_friction = 0.01\n[gravity]\ng_m_s2 = [0, 0, 0]\n"
       "[numerics]\nstiffness_scale = 1e-3\n";
  System sys = system_for(scene_from(t), v);
  for (int i = 0; i < 100000; ++i) sys.step();
  return sys.ledger.max_wall_overlap_over_d;
}

// A single impact reaches Hertz's largest overlap (15 m* v^2 / (16 E* sqrt R*))^(2/5) (a little
// less with damping); a column landing as one body presses its bottom sphere further into the soft
// Perspex floor, because the stiff steel contacts above carry the column's momentum into it.
// This is why a landing bed's wall overlaps exceed the two-body prediction (docs/design/overlap.md).
TEST(Collision, SingleImpactOverlapIsHertzAndColumnsPressFurther) {
  const double v = 0.8;
  const double E_star = 1e-3 / ((1 - kSteelNu * kSteelNu) / kSteelE + (1 - kPerspexNu * kPerspexNu) / kPerspexE);
  const double hertz = std::pow(15 * kMass * v * v / (16 * E_star * std::sqrt(1e-3)), 0.4) / 0.002;
  const double one = column_wall_overlap(1, v);
  EXPECT_LE(one / hertz, 1.0);
  EXPECT_GE(one / hertz, 0.95);
  double previous = one;
  for (int k : {2, 4, 8}) {
    const double o = column_wall_overlap(k, v);
    EXPECT_GT(o, previous * 1.1) << "column of " << k;
    previous = o;
  }
  EXPECT_GT(previous / hertz, 1.5);
}

// The automatic stiffness (numerics.stiffness_scale = 0, the default) puts Hertz's overlap of the
// softer pairing at the design impact speed at the target; a real impact then overlaps as Hertz says.
// One sphere launched at 1 m/s without gravity: the design speed is 2 m/s (two such spheres could meet).
TEST(Collision, AutomaticStiffnessPutsTheOverlapAtItsTarget) {
  auto automatic = [](double v) {
    const std::string t = wall_scene(1.0, v);
    return t.substr(0, t.find("[numerics]"));
  };
  const std::string text = automatic(1.0);
  const Scene s = scene_from(text);
  ASSERT_TRUE(s.numerics.stiffness_automatic);
  const double v_design = 2.0, d = 0.002, R = 1e-3;
  const double wall_E = 1 / ((1 - kSteelNu * kSteelNu) / kSteelE + (1 - kPerspexNu * kPerspexNu) / kPerspexE);
  const double pair_E = kSteelE / (2 * (1 - kSteelNu * kSteelNu));
  auto overlap = [&](double m, double r, double E, double v) {
    return std::pow(15 * m * v * v / (16 * E * std::sqrt(r)), 0.4) / d;
  };
  const double real = std::max(overlap(kMass, R, wall_E, v_design), overlap(kMass / 2, R / 2, pair_E, v_design));
  EXPECT_NEAR(s.numerics.stiffness_scale, std::pow(real / 0.03, 2.5), 1e-9 * s.numerics.stiffness_scale);
  EXPECT_LT(s.numerics.stiffness_scale, 1.0);

  System sys = system_for(s, v_design);
  for (int i = 0; i < 200000 && sys.p.vz[0] <= 0; ++i) sys.step();
  // At half the design speed the overlap is the target x (1/2)^(4/5).
  EXPECT_NEAR(sys.ledger.max_wall_overlap_over_d / (0.03 * std::pow(0.5, 0.8)), 1.0, 0.02);

  // Faster drives get stiffer contacts, up to the real moduli; a set scale is kept, for the fill too.
  const Scene fast = scene_from(automatic(20.0));
  EXPECT_DOUBLE_EQ(fast.numerics.stiffness_scale, 1.0);
  const Scene set = scene_from(text, {"numerics.stiffness_scale=2e-3"});
  EXPECT_FALSE(set.numerics.stiffness_automatic);
  EXPECT_DOUBLE_EQ(set.numerics.stiffness_scale, 2e-3);
  EXPECT_DOUBLE_EQ(set.numerics.fill_stiffness_scale, 2e-3);
  EXPECT_THROW(scene_from(text, {"numerics.overlap_target_over_d=0.06"}), SceneError);
}

// The overlap stop at the automatic stiffness says by how much to raise it: overlaps go as
// scale^-2/5, so the raise that brings the overlap seen to the target is (seen / target)^(5/2),
// at least kLeastStiffnessRaise, to two figures rounded up; a raised scene at that raise runs further on. No rerun
// where the scale was set by hand or the raise is at its cap.
TEST(Collision, AnOverlapStopAtTheAutomaticStiffnessSaysHowMuchStifferToRunAgain) {
  const Scene soft = scene_from(falling_column(""));
  const RunResult stopped = run_scene(soft, {});
  ASSERT_EQ(stopped.status, "failed");
  ASSERT_TRUE(stopped.overlap_stopped) << stopped.error;
  EXPECT_GT(stopped.max_overlap_over_d, 0.05);
  const double raise = stiffness_raise_for_rerun(soft, stopped);
  const double seen = std::max(stopped.max_overlap_over_d, stopped.hertz_overlap_over_d);
  const double exact = std::max(kLeastStiffnessRaise, std::pow(seen / 0.04, 2.5));
  EXPECT_GE(raise, exact);
  EXPECT_LT(raise, exact + 0.1 + 1e-9);  // two figures: 1.0 ... 9.9
  EXPECT_NEAR(raise * 10, std::round(raise * 10), 1e-9);

  const Scene raised = scene_from(falling_column(""), {"numerics.stiffness_raise=" + std::to_string(raise)});
  EXPECT_TRUE(raised.numerics.stiffness_automatic);
  EXPECT_NEAR(raised.numerics.stiffness_scale, raise * soft.numerics.stiffness_scale, 1e-12);
  // Unstopped (the bound out of the way), the column's deepest overlap falls as raise^-2/5, as the
  // rule assumes (the stopped run's overlap is where the stop cut the impact short, not its peak).
  const std::string unbounded = "max_overlap_over_d = 0.5\n";
  const RunResult peak = run_scene(scene_from(falling_column(unbounded)), {});
  const RunResult peak_raised =
      run_scene(scene_from(falling_column(unbounded), {"numerics.stiffness_raise=" + std::to_string(raise)}), {});
  ASSERT_EQ(peak.status, "ok") << peak.error;
  ASSERT_EQ(peak_raised.status, "ok") << peak_raised.error;
  std::printf("column: stopped at %.3g %% of d, raise %.2g; unstopped peak %.3g %% -> %.3g %% raised (raise^-0.4 = %.3f)\n",
              100 * stopped.max_overlap_over_d, raise, 100 * peak.max_overlap_over_d, 100 * peak_raised.max_overlap_over_d,
              std::pow(raise, -0.4));
  EXPECT_GT(peak.max_overlap_over_d, stopped.max_overlap_over_d);
  EXPECT_NEAR(peak_raised.max_overlap_over_d / peak.max_overlap_over_d, std::pow(raise, -0.4), 0.05);

  EXPECT_EQ(stiffness_raise_for_rerun(scene_from(falling_column("max_stiffness_raise = 1.0\n")), stopped), 0.0);
  EXPECT_DOUBLE_EQ(stiffness_raise_for_rerun(scene_from(falling_column("max_stiffness_raise = 1.2\n")), stopped), 1.2);
  Scene by_hand = scene_from(falling_column("stiffness_scale = 0.004\n"));
  RunResult hand = stopped;
  EXPECT_EQ(stiffness_raise_for_rerun(by_hand, hand), 0.0);
  RunResult other = stopped;
  other.overlap_stopped = false;  // a broken ledger is not mended by stiffness
  EXPECT_EQ(stiffness_raise_for_rerun(soft, other), 0.0);
  EXPECT_THROW(scene_from(falling_column("stiffness_scale = 0.004\nstiffness_raise = 2.0\n")), SceneError);
  EXPECT_THROW(scene_from(falling_column("stiffness_raise = 0.5\n")), SceneError);
  // The stop's words fit the contacts: scaled ones are too soft; the real moduli are not.
  EXPECT_NE(stopped.error.find("too soft"), std::string::npos) << stopped.error;
  const RunResult real = run_scene(scene_from(falling_column("stiffness_scale = 1.0\nmax_overlap_over_d = 0.0005\n")), {});
  ASSERT_TRUE(real.overlap_stopped) << real.error;
  EXPECT_NE(real.error.find("real moduli"), std::string::npos) << real.error;
  EXPECT_EQ(real.error.find("too soft"), std::string::npos) << real.error;
}

}  // namespace
}  // namespace rheomap::test

namespace rheomap::test {
namespace {

// The integrator's order on a binary collision: the exit velocity's error against the step, at
// steps of t_c / 10 ... t_c / 160. Elastic (e = 1), the exact exit velocity is the entry velocity
// and leapfrog's error must fall as dt^2; with damping the reference is the finest step, and the
// measured order is printed (the dissipative force uses the extrapolated velocity).
double exit_velocity_error_order(double e, std::vector<double>* errors_out) {
  const double v = 1.0;
  const Scene probe = scene_from(pair_scene(e, v));
  const double t_c = choose_time_step(probe, v).hertz_contact_s;
  std::vector<double> dts, rest;
  for (double div : {10.0, 20.0, 40.0, 80.0, 160.0, 1280.0}) {
    char dt[64];
    std::snprintf(dt, sizeof dt, "numerics.dt_s=%.17g", t_c / div);
    const Scene s = scene_from(pair_scene(e, v), {dt});
    dts.push_back(t_c / div);
    rest.push_back(collide(s, v, false).restitution);
  }
  const double reference = e == 1.0 ? 1.0 : rest.back();
  std::vector<double> err;
  for (std::size_t k = 0; k + 1 < rest.size(); ++k) err.push_back(std::fabs(rest[k] - reference));
  // Least-squares slope of log(error) against log(dt) over the first five steps.
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  const int n = static_cast<int>(err.size());
  for (int k = 0; k < n; ++k) {
    const double x = std::log(dts[k]), y = std::log(err[k]);
    sx += x, sy += y, sxx += x * x, sxy += x * y;
  }
  if (errors_out) *errors_out = err;
  return (n * sxy - sx * sy) / (n * sxx - sx * sx);
}

TEST(Integrator, ElasticCollisionConvergesAtSecondOrder) {
  std::vector<double> err;
  const double order = exit_velocity_error_order(1.0, &err);
  std::printf("e = 1: exit-velocity errors at t_c/10..t_c/160: %.2e %.2e %.2e %.2e %.2e, order %.2f\n", err[0], err[1], err[2],
              err[3], err[4], order);
  EXPECT_NEAR(order, 2.0, 0.25);
  EXPECT_LT(err[2], 1e-3);  // t_c / 40, the default's neighbourhood
}

TEST(Integrator, DampedCollisionOrderIsMeasured) {
  std::vector<double> err;
  const double order = exit_velocity_error_order(0.5, &err);
  std::printf("e = 0.5: restitution errors against t_c/1280 at t_c/10..t_c/160: %.2e %.2e %.2e %.2e %.2e, order %.2f\n", err[0],
              err[1], err[2], err[3], err[4], order);
  EXPECT_GT(order, 1.5);  // measured 1.76: close to second order with the extrapolated velocity
}

}  // namespace
}  // namespace rheomap::test
