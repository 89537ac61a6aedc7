// One run on two threads against one: the paper's settled bed, shaken from rest, where every
// sphere is in contact, so forces cross the threads' ranges at every step. The two differ only by
// the order of sums (round-off), so after a few hundred steps they agree to far below a contact's
// scale; a lost or doubled cross-range force would move spheres by orders of magnitude more.
#include <cmath>
#include <filesystem>

#include <gtest/gtest.h>

#include "sim/fill.hpp"
#include "sim/setup.hpp"
#include "sim/time_step.hpp"

namespace rheomap {
namespace {

System shaken_bed(int threads, long steps) {
  const auto cache = std::filesystem::temp_directory_path() / "rheomap_test_cache";
  const Scene s = load_scene_file(std::string(RHEOMAP_SOURCE_DIR) + "/gallery/scenes/paper.toml");
  FillOptions fo;
  fo.cache_dir = cache.string();
  FillInfo info;
  System sys = make_system(s, initial_spheres(s, fo, info), choose_time_step(s, drive_impact_speed_m_s(s)).dt_s);
  sys.threads = threads;
  sys.box.amplitude_m = s.drive.amplitude_m;
  sys.box.frequency_hz = s.drive.frequency_hz;
  for (long k = 0; k < steps; ++k) sys.step();
  return sys;
}

TEST(Threads, TwoThreadsGiveOneThreadsRunUpToRoundOff) {
  const long steps = 600;
  const System one = shaken_bed(1, steps), two = shaken_bed(2, steps);
  ASSERT_EQ(one.p.n, two.p.n);
  ASSERT_EQ(one.nlist.builds, two.nlist.builds);
  const double d = 2 * one.p.radius[0];
  double dx_max = 0, dv_max = 0, v_max = 0;
  for (std::size_t k = 0; k < one.p.n; ++k) {
    ASSERT_EQ(one.p.id[k], two.p.id[k]);  // the same slots: the lists were built alike
    dx_max = std::max({dx_max, std::fabs(one.p.x[k] - two.p.x[k]), std::fabs(one.p.z[k] - two.p.z[k])});
    dv_max = std::max(dv_max, std::fabs(one.p.vz[k] - two.p.vz[k]));
    v_max = std::max(v_max, std::fabs(one.p.vz[k]));
  }
  std::printf("after %ld steps: largest position difference %.2e d, velocity %.2e of the largest\n", steps, dx_max / d,
              dv_max / v_max);
  EXPECT_LT(dx_max / d, 1e-10);
  EXPECT_LT(dv_max / v_max, 1e-8);
  // The energy channels are the same sums in another order.
  const EnergyLedger &a = one.ledger, &b = two.ledger;
  EXPECT_GT(a.normal_damping_J, 0);
  EXPECT_NEAR(a.normal_damping_J, b.normal_damping_J, 1e-9 * a.normal_damping_J);
  EXPECT_NEAR(a.wall_work_J, b.wall_work_J, 1e-9 * std::fabs(a.wall_work_J));
  EXPECT_NEAR(a.sliding_J, b.sliding_J, 1e-9 * std::fabs(a.sliding_J) + 1e-30);
  EXPECT_NEAR(a.max_overlap_over_d, b.max_overlap_over_d, 1e-9 * a.max_overlap_over_d);
}

}  // namespace
}  // namespace rheomap
