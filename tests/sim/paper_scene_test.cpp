// The paper scene vibrated a few cycles at the automatic (reduced) stiffness and at the real
// moduli: the ledger closes, nothing leaves the box, and overlaps stay within Hertz's prediction
// at the largest impact speed seen.
#include <cstdio>
#include <filesystem>

#include <gtest/gtest.h>

#include "sim/run.hpp"

namespace rheomap {
namespace {

TEST(PaperScene, VibratedBedKeepsItsBooks) {
  const auto cache = std::filesystem::temp_directory_path() / "rheomap_test_cache";
  const Scene s = load_scene_file(std::string(RHEOMAP_SOURCE_DIR) + "/gallery/scenes/paper.toml",
                                  {"drive.cycles=4", "drive.record_cycles=2"});
  RunOptions opt;
  opt.fill.cache_dir = cache.string();
  const RunResult r = run_scene(s, opt);
  ASSERT_EQ(r.status, "ok") << r.error;  // no NaN, no sphere outside the box (checked every sample)
  EXPECT_TRUE(r.fill.settled);
  EXPECT_LT(r.energy_balance_residual, 1e-3);
  EXPECT_GT(r.totals.wall_work_J, 0);
  EXPECT_GT(r.dissipated_per_cycle_J, 0);
  // The largest overlap, of any contact, within 1.25 x Hertz's for the scene's materials (the
  // softer pairing, steel on Perspex) at the largest impact speed the run saw.
  EXPECT_LE(r.max_overlap_over_d, 1.25 * r.hertz_overlap_over_d);
  // Pairs are binary impacts: within 1.25 x Hertz at their own fastest impact.
  EXPECT_LE(r.max_pair_overlap_over_d, 1.25 * r.hertz_pair_overlap_over_d);
  // Walls at their own fastest impact are not bounded so: a landing bed presses its bottom layer
  // into the soft floor with the column's momentum (1.3-1.5x; collision_test shows columns do it).
  EXPECT_GT(r.max_wall_overlap_over_d, 0);
  std::printf("overlap/d %.4f, bound %.4f (ratio %.2f); wall %.4f vs its own Hertz %.4f; pair %.4f vs %.4f\n",
              r.max_overlap_over_d, r.hertz_overlap_over_d, r.max_overlap_over_d / r.hertz_overlap_over_d,
              r.max_wall_overlap_over_d, r.hertz_wall_overlap_over_d, r.max_pair_overlap_over_d, r.hertz_pair_overlap_over_d);
  // The time step obeys both rules.
  EXPECT_LE(r.time_step.dt_s, s.numerics.rayleigh_fraction * r.time_step.rayleigh_s * (1 + 1e-12));
  EXPECT_LE(r.time_step.dt_s, s.numerics.contact_time_fraction * r.time_step.hertz_contact_s * (1 + 1e-12));
}

// The top corner of the paper's plane, A = 5 mm, f = 150 Hz (Gamma 453), with every numerical
// setting at its default: the automatic stiffness goes to the real moduli there. No NaN, nobody
// leaves the box (status ok), the ledger closes to 1e-3 and no overlap reaches 5 % of d.
// (psi against the stiffest setting needs the 40-cycle study: gallery/accuracy/paper_a5f150.)
TEST(PaperScene, ExtremeDriveWithDefaultsStaysResolved) {
  const auto cache = std::filesystem::temp_directory_path() / "rheomap_test_cache";
  const Scene s =
      load_scene_file(std::string(RHEOMAP_SOURCE_DIR) + "/gallery/scenes/paper.toml",
                      {"drive.amplitude_m=0.005", "drive.frequency_hz=150", "drive.cycles=6", "drive.record_cycles=2"});
  ASSERT_TRUE(s.numerics.stiffness_automatic);
  RunOptions opt;
  opt.fill.cache_dir = cache.string();
  const RunResult r = run_scene(s, opt);
  ASSERT_EQ(r.status, "ok") << r.error;
  EXPECT_LT(r.energy_balance_residual, 1e-3);
  EXPECT_LT(r.max_overlap_over_d, 0.05);
  EXPECT_GT(r.totals.max_wall_impact_m_s, 2.0);  // the bed is thrown hard against the walls
  std::printf("extreme: stiffness %.3g, dt %.3g s, ledger %.2e, overlap/d %.4f, fastest impacts %.2f (pair) %.2f (wall) m/s\n",
              s.numerics.stiffness_scale, r.time_step.dt_s, r.energy_balance_residual, r.max_overlap_over_d,
              r.totals.max_pair_impact_m_s, r.totals.max_wall_impact_m_s);
}

// Real steel on real Perspex (stiffness_scale = 1, dt ~ 1.3e-7 s): 200 of the paper's spheres in its
// box, so that CI can afford the 760 000 steps of three cycles; the full 2000-sphere bed, measured
// once, is in docs/validation.md. The ledger closes to 1e-4 and the overlaps are Hertz's.
TEST(PaperScene, RealStiffnessRunsStably) {
  const auto cache = std::filesystem::temp_directory_path() / "rheomap_test_cache";
  const Scene s =
      load_scene_file(std::string(RHEOMAP_SOURCE_DIR) + "/gallery/scenes/paper.toml",
                      {"particles.count=200", "numerics.stiffness_scale=1", "drive.cycles=3", "drive.record_cycles=1"});
  RunOptions opt;
  opt.fill.cache_dir = cache.string();
  const RunResult r = run_scene(s, opt);
  ASSERT_EQ(r.status, "ok") << r.error;
  EXPECT_LT(r.energy_balance_residual, 1e-4);
  EXPECT_GT(r.totals.wall_work_J, 0);
  EXPECT_LE(r.max_overlap_over_d, 1.25 * r.hertz_overlap_over_d);
  EXPECT_GT(r.max_overlap_over_d, 0.5 * r.hertz_overlap_over_d);  // the spheres did hit something
  std::printf("real stiffness: dt %.3g s, %ld steps, ledger %.2e, overlap/d %.4f vs Hertz %.4f\n", r.time_step.dt_s, r.steps,
              r.energy_balance_residual, r.max_overlap_over_d, r.hertz_overlap_over_d);
}

}  // namespace
}  // namespace rheomap
