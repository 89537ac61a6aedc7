// Run control on synthetic per-cycle books with known answers: a noisy stationary bed stops once its
// interval reaches the tolerance (never before the stationary minimum) with the true psi inside;
// a bed resting on the floor stops as solid, one that flies does not; a drifting or two-level
// series never counts as converged; a tighter tolerance needs more cycles.
#include "sim/run_control.hpp"

#include <cmath>
#include <random>
#include <vector>

#include <gtest/gtest.h>

using namespace rheomap;

namespace {
constexpr double kRef = 2.0;  // E_ref, J

// Books of a bed whose psi per cycle is psi + sd e_i (e an AR(1) of lag-one correlation phi), flying
// (floor force 0 at some sample of every cycle) unless `resting`.
std::vector<CycleRecord> books(std::mt19937_64& rng, int n, double psi, double sd, double phi, bool resting = false) {
  std::normal_distribution<double> z(0.0, 1.0);
  std::vector<CycleRecord> c(n);
  double e = z(rng);
  for (int i = 0; i < n; ++i) {
    c[i].index = i;
    c[i].wall_work_J = kRef * (psi + sd * e);
    c[i].min_floor_force_over_weight = resting ? 0.4 : 0.0;
    e = phi * e + std::sqrt(1 - phi * phi) * z(rng);
  }
  return c;
}

// The cycles after which judge_stop first says something other than Running (0: never, up to n).
int first_stop(const std::vector<CycleRecord>& all, const RunControlSpec& rc, StopReason& why) {
  for (std::size_t n = 1; n <= all.size(); ++n) {
    why = judge_stop({all.begin(), all.begin() + static_cast<long>(n)}, kRef, rc);
    if (why != StopReason::Running) return static_cast<int>(n);
  }
  return 0;
}
}  // namespace

TEST(RunControl, ANoisyBedStopsOnceItsIntervalReachesTheToleranceWithTheTruthInside) {
  std::mt19937_64 rng(5);
  RunControlSpec rc;  // 3 %, floor 0.005, 20 stationary cycles
  int stopped = 0, covered = 0;
  const int beds = 200;
  for (int b = 0; b < beds; ++b) {
    const auto all = books(rng, 400, 0.25, 0.025, 0.3);  // 10 % cycle to cycle
    StopReason why;
    const int n = first_stop(all, rc, why);
    if (n == 0) continue;
    ++stopped;
    EXPECT_EQ(why, StopReason::Converged);
    EXPECT_GE(n, rc.min_stationary_cycles);
    std::vector<double> w;
    for (int i = 0; i < n; ++i) w.push_back(all[i].wall_work_J);
    const CycleSeries at_stop = cycle_series(w, kRef);
    ASSERT_TRUE(at_stop.psi && at_stop.psi_half_width);
    EXPECT_LE(*at_stop.psi_half_width, rc.tolerance * *at_stop.psi);
    // The interval the run stopped on is the one it reports (the recorded cycles only check it).
    covered += std::fabs(*at_stop.psi - 0.25) <= *at_stop.psi_half_width;
  }
  EXPECT_EQ(stopped, beds) << "a stationary bed with 10 % noise is known to 3 % within 400 cycles";
  // Stopping when the interval first fits favours short, lucky intervals (optional stopping): the
  // coverage falls below the 95 % of a fixed-length run (86 % measured with this seed).
  EXPECT_GE(covered, 0.85 * beds) << covered << " of " << beds;
}

TEST(RunControl, ATighterToleranceNeedsMoreCycles) {
  RunControlSpec loose, tight;
  loose.tolerance = 0.05, tight.tolerance = 0.02;
  double n_loose = 0, n_tight = 0;
  std::mt19937_64 rng(9);
  for (int b = 0; b < 40; ++b) {
    const auto all = books(rng, 600, 0.25, 0.025, 0.0);
    StopReason why;
    n_loose += first_stop(all, loose, why);
    n_tight += first_stop(all, tight, why);
  }
  // Half-width ~ 1 / sqrt(n): 2.5 x tighter wants ~6 x the cycles (less the fixed warm-up).
  EXPECT_GT(n_tight, 3 * n_loose) << n_loose / 40 << " vs " << n_tight / 40;
}

TEST(RunControl, ABedRestingOnTheFloorStopsAsSolidAndAFlyingOneDoesNot) {
  std::mt19937_64 rng(3);
  RunControlSpec rc;
  StopReason why;
  const auto resting = books(rng, 40, 0.002, 0.0002, 0.0, true);
  EXPECT_EQ(first_stop(resting, rc, why), kRestingCycles + 2);
  EXPECT_EQ(why, StopReason::Solid);
  // The same small psi from a bed that leaves the floor every cycle is measured, not bounded.
  const auto flying = books(rng, 40, 0.002, 0.0002, 0.0, false);
  first_stop(flying, rc, why);
  EXPECT_NE(why, StopReason::Solid);
  // And a resting bed that dissipates more than the floor is no solid either.
  const auto lossy = books(rng, 40, 0.05, 0.001, 0.0, true);
  first_stop(lossy, rc, why);
  EXPECT_NE(why, StopReason::Solid);
}

TEST(RunControl, ADriftingOrTwoLevelSeriesNeverConverges) {
  std::mt19937_64 rng(11);
  RunControlSpec rc;
  rc.tolerance = 0.2;  // loose enough that only the drift or the levels can hold it back
  auto drift = books(rng, 150, 0.25, 0.005, 0.0);
  for (std::size_t i = 0; i < drift.size(); ++i) drift[i].wall_work_J *= 1 + 0.01 * static_cast<double>(i);
  StopReason why;
  EXPECT_EQ(first_stop(drift, rc, why), 0) << "a bed still compacting is not known";
  // A bed switching between psi 0.25 and 1.25 in runs of 15 cycles.
  auto levels = books(rng, 150, 0.25, 0.01, 0.0);
  for (std::size_t i = 0; i < levels.size(); ++i)
    if ((i / 15) % 2) levels[i].wall_work_J += kRef * 1.0;
  EXPECT_EQ(first_stop(levels, rc, why), 0) << "a bed with two states has no one psi";
}

TEST(RunControl, TheToleranceIsRelativeAboveTheFloorAndAbsoluteBelow) {
  RunControlSpec rc;
  EXPECT_DOUBLE_EQ(psi_tolerance(rc, 1.0), 0.03);
  EXPECT_DOUBLE_EQ(psi_tolerance(rc, -1.0), 0.03);
  EXPECT_DOUBLE_EQ(psi_tolerance(rc, 0.1), 0.005);
  EXPECT_STREQ(stop_reason_name(StopReason::Solid), "solid");
}
