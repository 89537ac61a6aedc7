// The statistics of a per-cycle series on synthetic series with known answers: the interval covers
// the true mean at its stated rate, a transient is cut, a drift is not stationary, a two-level
// series is flagged and an alternating one is not, a rhythm's period is found.
#include "sim/cycle_statistics.hpp"

#include <cmath>
#include <cstdio>
#include <random>
#include <vector>

#include <gtest/gtest.h>

using namespace rheomap;

namespace {
// x_i = mean + e_i, e an AR(1) process with lag-one correlation phi and unit variance, from its
// stationary distribution.
std::vector<double> ar1(std::mt19937_64& rng, std::size_t n, double mean, double phi) {
  std::normal_distribution<double> z(0.0, 1.0);
  std::vector<double> x(n);
  double e = z(rng);
  const double s = std::sqrt(1 - phi * phi);
  for (std::size_t i = 0; i < n; ++i) {
    x[i] = mean + e;
    e = phi * e + s * z(rng);
  }
  return x;
}
}  // namespace

TEST(CycleStatistics, TheIntervalCoversTheTrueMeanAtItsStatedRate) {
  std::mt19937_64 rng(17);
  for (double phi : {0.0, 0.5}) {
    int covered = 0;
    const int series = 2000;
    for (int k = 0; k < series; ++k) {
      const auto x = ar1(rng, 200, 3.0, phi);
      const MeanInterval m = batch_means_interval(x);
      ASSERT_GT(m.half_width, 0);
      covered += std::fabs(m.mean - 3.0) <= m.half_width;
    }
    const double rate = static_cast<double>(covered) / series;
    std::printf("AR(1), phi %.1f, 200 cycles: the 95 %% interval covered the mean in %d of %d series\n", phi, covered, series);
    EXPECT_NEAR(rate, 0.95, 0.03) << "phi " << phi;
  }
}

// At the lengths runs have (a 60-cycle drive less its warm-up): batches of at least 2 g cycles.
TEST(CycleStatistics, TheIntervalCoversTheTrueMeanInShortCorrelatedSeries) {
  std::mt19937_64 rng(29);
  for (std::size_t n : {40, 60}) {
    int covered = 0, resolved = 0;
    const int series = 2000;
    for (int k = 0; k < series; ++k) {
      const MeanInterval m = batch_means_interval(ar1(rng, n, 3.0, 0.5));
      if (m.half_width < 0) continue;
      ++resolved;
      covered += std::fabs(m.mean - 3.0) <= m.half_width;
    }
    std::printf("AR(1), phi 0.5, %zu cycles: an interval in %d of %d series, covering the mean in %d\n", n, resolved, series,
                covered);
    EXPECT_GE(resolved, 0.9 * series);  // the rest: fewer than 4 batches of 2 g cycles, no interval given
    EXPECT_NEAR(static_cast<double>(covered) / resolved, 0.95, 0.03) << n << " cycles";
  }
}

TEST(CycleStatistics, TheInefficiencyOfAnAr1SeriesIsItsCorrelationTime) {
  std::mt19937_64 rng(5);
  double g = 0;
  for (int k = 0; k < 50; ++k) g += statistical_inefficiency(ar1(rng, 4000, 0.0, 0.5)) / 50;
  EXPECT_NEAR(g, (1 + 0.5) / (1 - 0.5), 0.3);  // g = (1 + phi) / (1 - phi)
  EXPECT_NEAR(statistical_inefficiency(ar1(rng, 4000, 0.0, 0.0)), 1.0, 0.15);
}

TEST(CycleStatistics, MserCutsTheWarmUpAndCallsADriftUnsteady) {
  std::mt19937_64 rng(3);
  auto x = ar1(rng, 60, 1.0, 0.3);
  for (std::size_t i = 0; i < x.size(); ++i) x[i] += 8.0 * std::exp(-static_cast<double>(i) / 4.0);  // a transient
  const WarmUpCut cut = mser5_cut(x);
  EXPECT_TRUE(cut.judged);
  EXPECT_TRUE(cut.stationary);
  EXPECT_FALSE(mser5_cut(std::vector<double>(8, 1.0)).judged);  // 8 cycles: too short to say
  EXPECT_GE(cut.start, 5u);
  EXPECT_LE(cut.start, 30u);
  // Over many series: a steady one is called stationary, one drifting by 12 sd over its 60 cycles not.
  int steady = 0, drifting = 0;
  const int series = 500;
  for (int k = 0; k < series; ++k) {
    steady += mser5_cut(ar1(rng, 60, 0.0, 0.3)).stationary;
    auto drift = ar1(rng, 60, 0.0, 0.3);
    for (std::size_t i = 0; i < drift.size(); ++i) drift[i] += 0.2 * static_cast<double>(i);
    drifting += mser5_cut(drift).stationary;
  }
  std::printf("60 cycles: steady series called stationary %d of %d, drifting ones %d of %d\n", steady, series, drifting, series);
  EXPECT_GE(steady, 0.9 * series);
  EXPECT_LE(drifting, 0.05 * series);
}

TEST(CycleStatistics, ATwoLevelSeriesIsFlaggedAndAnAlternatingOneIsPeriodTwo) {
  std::mt19937_64 rng(11);
  std::normal_distribution<double> z(0.0, 0.1);
  std::vector<double> two, alternating;
  for (int i = 0; i < 40; ++i) two.push_back((i < 12 || i >= 30 ? 1.0 : 3.0) + z(rng));  // a second state for 18 cycles
  for (int i = 0; i < 40; ++i) alternating.push_back((i % 2 ? 1.0 : 3.0) + z(rng));
  const Levels l = level_split(two);
  EXPECT_TRUE(l.two_levels);
  EXPECT_NEAR(l.low, 1.0, 0.1);
  EXPECT_NEAR(l.high, 3.0, 0.1);
  EXPECT_NEAR(l.fraction_high, 18.0 / 40, 1e-12);
  EXPECT_FALSE(level_split(alternating).two_levels);
  EXPECT_EQ(motion_period(alternating), 2);
  EXPECT_FALSE(level_split(ar1(rng, 40, 0.0, 0.5)).two_levels);
  EXPECT_FALSE(level_split(std::vector<double>(40, 0.0)).two_levels);  // an undriven run: no work, one level
  EXPECT_FALSE(level_split(std::vector<double>(40, 0.5)).two_levels);
}

TEST(CycleStatistics, ARhythmsPeriodIsFoundAndNoiseHasNone) {
  std::mt19937_64 rng(23);
  std::normal_distribution<double> z(0.0, 0.1);
  std::vector<double> three, four;
  for (int i = 0; i < 36; ++i) three.push_back(std::vector<double>{0.2, 0.5, 1.4}[i % 3] + z(rng));
  for (int i = 0; i < 36; ++i) four.push_back(std::vector<double>{0.2, 0.9, 0.4, 1.4}[i % 4] + z(rng));
  EXPECT_EQ(motion_period(three), 3);
  EXPECT_EQ(motion_period(four), 4);
  EXPECT_EQ(motion_period(ar1(rng, 40, 1.0, 0.3)), 1);
  // Short noise finds no rhythm by chance: two periods (2 and 3) tested at 1 % each.
  int false_rhythms = 0;
  for (int k = 0; k < 500; ++k) false_rhythms += motion_period(ar1(rng, 12, 0.0, 0.0)) > 1;
  std::printf("white noise, 12 cycles: a period above 1 in %d of 500 series\n", false_rhythms);
  EXPECT_LE(false_rhythms, 15);
  // Batches of whole periods: the rhythm's interval is as narrow as its noise, not its swing.
  const MeanInterval m = batch_means_interval(three, 3);
  EXPECT_LT(m.half_width, 0.1);
  EXPECT_NEAR(m.mean, (0.2 + 0.5 + 1.4) / 3, 0.1);
}

TEST(CycleStatistics, StudentsQuantileMatchesTheTables) {
  EXPECT_DOUBLE_EQ(student_t_975(9), 2.262);
  EXPECT_NEAR(student_t_975(40), 2.021, 2e-3);
  EXPECT_NEAR(student_t_975(120), 1.980, 2e-3);
}
