// A warm start (particles.start_from): a run begins from another run's last frame, which closes a
// cycle at top dead centre, instead of the settled bed; other spheres are refused.
#include "sim/warm_start.hpp"

#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <string>

#include <gtest/gtest.h>

#include "sim/run.hpp"
#include "sim/run_control.hpp"
#include "sim/run_reader.hpp"
#include "tests/sim/test_support.hpp"

namespace fs = std::filesystem;
using namespace rheomap;

namespace {
// 60 spheres in a 20 x 6 x 20 mm box, a bouncing bed at A = 2 mm, f = 40 Hz (Gamma 13).
std::string sixty_spheres(int cycles, int record_cycles, int count = 60) {
  return "[container]\nsize_m = [0.02, 0.006, 0.02]\n[drive]\namplitude_m = 0.002\nfrequency_hz = 40.0\ncycles = " +
         std::to_string(cycles) + "\nrecord_cycles = " + std::to_string(record_cycles) +
         "\n[particles]\ncount = " + std::to_string(count) +
         "\nseed = 3\n[output]\nframes_per_cycle = 8\n[run_control]\nmode = \"fixed\"\n";
}

struct Dirs {
  fs::path root = fs::temp_directory_path() / ("rheomap_warm_" + std::to_string(::getpid()));
  Dirs() { fs::remove_all(root); }
  ~Dirs() { fs::remove_all(root); }
};

RunResult run_into(const Scene& s, const fs::path& out, const fs::path& cache) {
  RunOptions opt;
  opt.out_dir = out.string();
  opt.fill.cache_dir = cache.string();
  opt.checkpoint_every_s = 0;
  return run_scene(s, opt);
}
}  // namespace

TEST(WarmStart, TheBedStartsWhereTheOtherRunLeftItRelativeToTheBox) {
  Dirs d;
  const RunResult a = run_into(test::scene_from(sixty_spheres(6, 2)), d.root / "a", d.root / "cache");
  ASSERT_EQ(a.status, "ok") << a.error;
  const Scene b = test::scene_from(sixty_spheres(6, 2), {"particles.start_from=\"" + (d.root / "a").string() + "\""});
  WarmStart from;
  const auto spheres = warm_start_spheres(b, from);
  const RunReader run((d.root / "a" / "run.h5").string());
  const RunFrame last = run.frame(run.frames() - 1);
  EXPECT_EQ(from.cycles_run, 6);
  EXPECT_DOUBLE_EQ(from.frame_t_s, last.t_s);
  EXPECT_DOUBLE_EQ(from.frequency_hz, 40.0);
  // The last frame closes the sixth cycle at top dead centre, where every run starts: the box there
  // is at its top, A, and at rest (to the step's rounding of the frame's time).
  const double box_speed = 2 * M_PI * 40.0 * 0.002;
  EXPECT_NEAR(last.box_z_m, 0.002, 1e-3 * 0.002);
  EXPECT_LT(std::abs(last.box_vz_m_s), 0.01 * box_speed);
  ASSERT_EQ(spheres.size(), 60u);
  for (std::size_t k = 0; k < spheres.size(); ++k) {
    EXPECT_EQ(spheres[k].position_m.z, static_cast<double>(last.position[3 * k + 2]) - last.box_z_m) << k;
    EXPECT_EQ(spheres[k].velocity_m_s.z, static_cast<double>(last.velocity[3 * k + 2]) - last.box_vz_m_s) << k;
    EXPECT_EQ(spheres[k].position_m.x, static_cast<double>(last.position[3 * k])) << k;
    EXPECT_GT(spheres[k].position_m.z, 0.0) << k;  // inside the box, above its floor
    EXPECT_LT(spheres[k].position_m.z, 0.02) << k;
  }
}

// The same drive continued from a run's end needs no warm-up: its first cycle is one of the running
// bed's, where the settled bed's first cycle (lifting a bed at rest) is not; and its energy ledger
// closes as well as a fresh run's.
TEST(WarmStart, ContinuingTheSameDriveNeedsNoWarmUpAndTheLedgerCloses) {
  Dirs d;
  const RunResult a = run_into(test::scene_from(sixty_spheres(20, 2)), d.root / "a", d.root / "cache");
  ASSERT_EQ(a.status, "ok") << a.error;
  const Scene warm = test::scene_from(sixty_spheres(20, 2), {"particles.start_from=\"" + (d.root / "a").string() + "\""});
  const RunResult b = run_into(warm, d.root / "b", d.root / "cache");
  ASSERT_EQ(b.status, "ok") << b.error;
  EXPECT_EQ(b.warm_start.cycles_run, 20);
  EXPECT_TRUE(a.warm_start.run_file.empty());
  std::vector<double> wa, wb;
  for (const auto& c : a.cycles) wa.push_back(c.wall_work_J);
  for (const auto& c : b.cycles) wb.push_back(c.wall_work_J);
  const double e_ref = 1.0;  // the cut does not depend on the scale
  const CycleSeries sa = cycle_series(wa, e_ref), sb = cycle_series(wb, e_ref);
  std::printf("warm-up cut: settled bed at cycle %d, warm start at cycle %d; first cycles' wall work %.3g vs %.3g J\n",
              sa.stationary_from_cycle, sb.stationary_from_cycle, wa[0], wb[0]);
  const double lo = *std::min_element(wa.begin() + sa.stationary_from_cycle, wa.end());
  const double hi = *std::max_element(wa.begin() + sa.stationary_from_cycle, wa.end());
  EXPECT_GT(wa[0], hi);  // the transient
  EXPECT_GE(wb[0], lo);
  EXPECT_LE(wb[0], hi);
  EXPECT_LE(sb.stationary_from_cycle, sa.stationary_from_cycle);
  EXPECT_LT(std::abs(b.energy_balance_residual), 1e-3);
}

TEST(WarmStart, OtherSpheresOrNoRunAreRefusedNamingTheKey) {
  Dirs d;
  ASSERT_EQ(run_into(test::scene_from(sixty_spheres(4, 1)), d.root / "a", d.root / "cache").status, "ok");
  const Scene fewer = test::scene_from(sixty_spheres(4, 1, 50), {"particles.start_from=\"" + (d.root / "a").string() + "\""});
  WarmStart from;
  try {
    warm_start_spheres(fewer, from);
    FAIL() << "50 spheres started from a run of 60";
  } catch (const SceneError& e) {
    EXPECT_NE(std::string(e.what()).find("particles.start_from"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("60"), std::string::npos) << e.what();
  }
  EXPECT_THROW(test::scene_from(sixty_spheres(4, 1), {"particles.start_from=\"" + (d.root / "nowhere").string() + "\""}),
               SceneError);
}
