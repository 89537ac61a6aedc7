// Conservation and passivity: an elastic gas conserves energy; friction never creates it.
#include <cmath>
#include <filesystem>
#include <numbers>

#include <gtest/gtest.h>

#include "tests/sim/test_support.hpp"

namespace rheomap::test {
namespace {

// 60 elastic, frictionless spheres with random velocities in a closed static box, no gravity.
std::string gas_scene() {
  std::string t =
      "[container]\nsize_m = [0.02, 0.02, 0.02]\n[drive]\namplitude_m = 0.0\n[particles]\nfill = \"explicit\"\n"
      "[contact]\nrestitution = 1.0\nfriction = 0.0\nrolling_friction = 0.0\n[gravity]\ng_m_s2 = [0, 0, 0]\n"
      "[numerics]\nstiffness_scale = 1e-3\n";  // fixed, so the step count and the collisions do not move with the rule
  std::uint64_t state = 12345;
  auto u = [&] {
    state = state * 6364136223846793005ULL + 1442695040888963407ULL;
    return static_cast<double>(state >> 11) * 0x1.0p-53;
  };
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j)
      for (int k = 0; k < 4; ++k) {
        if (i * 16 + j * 4 + k >= 60) continue;
        char buf[256];
        std::snprintf(buf, sizeof buf, "[[particles.explicit]]\nposition_m = [%g, %g, %g]\nvelocity_m_s = [%g, %g, %g]\n",
                      0.0025 + 0.005 * i, 0.0025 + 0.005 * j, 0.0025 + 0.005 * k, 2 * u() - 1, 2 * u() - 1, 2 * u() - 1);
        t += buf;
      }
  return t;
}

TEST(Energy, ElasticGasConservesEnergyThroughThousandsOfCollisions) {
  const Scene s = scene_from(gas_scene());
  System sys = system_for(s, drive_impact_speed_m_s(s));
  const std::size_t n = sys.p.n;
  std::vector<char> touching(n * n, 0);
  long collisions = 0;
  double e0 = 0, worst = 0, last = 0;
  std::vector<double> jumps;  // the energy's change between consecutive moments with no contact in progress
  const long steps = std::lround(1.0 / sys.dt_s);
  for (long step = 0; step < steps; ++step) {
    sys.forces_and_kick();
    // Compared when no contact is in progress: inside a contact leapfrog's energy carries its
    // bounded O((omega dt)^2) oscillation, which is not a loss or a gain.
    const StoredEnergy st = sys.stored_energy();
    const double e = st.total_J();
    if (step == 0) e0 = last = e;
    if (st.elastic_J == 0) {
      worst = std::max(worst, std::fabs(e - e0) / e0);
      if (e != last) jumps.push_back((e - last) / e0);
      last = e;
    }
    for (std::size_t a = 0; a < n; ++a)
      for (std::size_t b = a + 1; b < n; ++b) {
        const int ia = sys.p.id[a], ib = sys.p.id[b];
        const double dx = sys.p.x[a] - sys.p.x[b], dy = sys.p.y[a] - sys.p.y[b], dz = sys.p.z[a] - sys.p.z[b];
        const double rs = sys.p.radius[a] + sys.p.radius[b];
        const char now = dx * dx + dy * dy + dz * dz < rs * rs;
        char& was = touching[ia * n + ib];
        if (now && !was) ++collisions;
        was = now;
      }
    sys.drift();
  }
  EXPECT_GE(collisions, 1000);
  // What the integrator owes, whatever trajectory round-off picks from this chaotic gas: each
  // collision returns the energy it borrowed to within leapfrog's O((omega dt)^2), and these errors
  // carry no sign, so the net change is a random walk's (no drift), and so is its largest excursion.
  double net = 0, squares = 0, largest = 0;
  for (double j : jumps) net += j, squares += j * j, largest = std::max(largest, std::fabs(j));
  const double walk = std::sqrt(squares);
  EXPECT_LT(largest, 5e-5) << "the largest error of one contact-free interval's collisions";
  EXPECT_LT(std::fabs(net), 3 * walk) << "a drift, not a random walk: net " << net << " over " << jumps.size() << " intervals";
  EXPECT_LT(worst, 4 * walk) << "after " << collisions << " collisions";
}

// A sphere onto the floor, or onto a resting sphere (impact parameter 2r sin theta), at angle
// theta from the normal, with spin; no gravity.
double energy_ratio_of_oblique_impact(double theta_deg, double spin_rad_s, bool pair) {
  const double v = 1.0, th = theta_deg * std::numbers::pi / 180;
  char buf[1024];
  if (pair)
    std::snprintf(buf, sizeof buf,
                  "[container]\nsize_m = [0.03, 0.03, 0.03]\n[drive]\namplitude_m = 0.0\n[particles]\nfill = \"explicit\"\n"
                  "[[particles.explicit]]\nposition_m = [0.015, 0.015, 0.015]\n"
                  "[[particles.explicit]]\nposition_m = [%g, 0.015, 0.019]\nvelocity_m_s = [0, 0, %g]\n"
                  "angular_velocity_rad_s = [0, %g, 0]\n"
                  "[contact]\nrestitution = 0.92\nfriction = 0.3\nrolling_friction = 0.01\n[gravity]\ng_m_s2 = [0, 0, 0]\n"
                  "[numerics]\nstiffness_scale = 1e-3\n",
                  0.015 + 0.002 * std::sin(th), -v, spin_rad_s);
  else
    std::snprintf(buf, sizeof buf,
                  "[container]\nsize_m = [0.05, 0.01, 0.01]\n[drive]\namplitude_m = 0.0\n[particles]\nfill = \"explicit\"\n"
                  "[[particles.explicit]]\nposition_m = [0.02, 0.005, 0.0015]\nvelocity_m_s = [%g, 0, %g]\n"
                  "angular_velocity_rad_s = [0, %g, 0]\n"
                  "[contact]\nrestitution = 0.92\nfriction = 0.3\nrolling_friction = 0.01\n[gravity]\ng_m_s2 = [0, 0, 0]\n"
                  "[numerics]\nstiffness_scale = 1e-3\n",
                  v * std::sin(th), -v * std::cos(th), spin_rad_s);
  const Scene s = scene_from(buf);
  System sys = system_for(s, drive_impact_speed_m_s(s));
  sys.forces_and_kick();
  const double e0 = total_energy(sys);
  double worst = 0;
  int impacts = 0;
  bool touching = false;
  for (int step = 0; step < 20000; ++step) {
    sys.drift();
    sys.forces_and_kick();
    // Before and after each impact; mid-contact the total-form Mindlin spring may hold energy it
    // gained by stiffening (booked in the ledger), which is returned or lost by the contact's end.
    const StoredEnergy st = sys.stored_energy();
    const bool now = st.elastic_J > 0;
    if (touching && !now) {
      ++impacts;
      worst = std::max(worst, st.total_J() / e0);
    }
    touching = now;
  }
  EXPECT_GE(impacts, 1);
  return worst;
}

TEST(Energy, ObliqueAndGrazingImpactsWithFrictionNeverGainEnergy) {
  for (bool pair : {false, true})
    for (double theta : {5.0, 20.0, 45.0, 70.0, 85.0, 89.0})
      for (double spin : {-2000.0, 0.0, 2000.0}) {
        const double worst = energy_ratio_of_oblique_impact(theta, spin, pair);
        EXPECT_LE(worst, 1.0 + 1e-9) << (pair ? "pair" : "wall") << ", theta = " << theta << ", spin = " << spin;
      }
}

// A bed at rest on a floor shaken below g (Gamma 0.45): 200 of the paper's spheres, ~10 layers
// deep in a 10 x 6 mm box. Rolling friction makes resting spheres' spin chatter about 0; its work
// booked at the predicted omega(t) came to 2-3 x what it takes (the ledger missed by 4e-4 of the
// work of lifting the bed a diameter); booked over the step's actual motion it closes to round-off.
TEST(Energy, ABedAtRestBooksItsRollingFrictionExactly) {
  const auto cache = std::filesystem::temp_directory_path() / "rheomap_test_cache";
  const Scene s = load_scene_file(std::string(RHEOMAP_SOURCE_DIR) + "/gallery/scenes/paper.toml",
                                  {"particles.count=200", "container.size_m=[0.01, 0.006, 0.05]", "drive.amplitude_m=0.0005",
                                   "drive.frequency_hz=15", "drive.cycles=1", "drive.record_cycles=1"});
  RunOptions opt;
  opt.fill.cache_dir = cache.string();
  const RunResult r = run_scene(s, opt);
  ASSERT_EQ(r.status, "ok") << r.error;
  EXPECT_GT(r.totals.rolling_J, 0);
  EXPECT_GT(r.totals.rolling_J, 0.1 * r.totals.dissipated_J());  // the term is there to be booked
  EXPECT_LT(r.energy_balance_residual, 1e-6);
}

}  // namespace
}  // namespace rheomap::test
