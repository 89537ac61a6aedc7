#pragma once
// Statistics of a per-cycle series (one observation per drive cycle: the wall work, say): where it
// becomes stationary (MSER-5), its statistical inefficiency, the period of the motion, a 95 %
// confidence interval of its mean by batch means over whole periods, and whether it switches
// between two levels (a bed with two states).
#include <cstddef>
#include <vector>

namespace rheomap {

// The warm-up cut by MSER-5 (White 1997; batches of 5 observations): the start, in observations, in
// the first half of the series, that minimises the squared standard error of the remaining batch
// means. `stationary`: what remains has no trend (its least-squares slope within 3 standard errors
// of 0, the error from the residuals' statistical inefficiency), so the series no longer drifts.
struct WarmUpCut {
  std::size_t start = 0;
  bool judged = false;  // false below 10 observations: too short to say
  bool stationary = false;
};
WarmUpCut mser5_cut(const std::vector<double>& x);

// g = 1 + 2 sum_t (1 - t/N) C(t)/C(0), summed until C(t) first drops to <= 0 (g >= 1); the series'
// effective sample count is N / g.
double statistical_inefficiency(const std::vector<double>& x);

// The period of the motion in cycles (1 to max_period): the shortest p, seen at least 4 times, whose
// cycle-phase means hold at least half the series' variance, nine tenths of what any period up to
// max_period holds, and more than the same series shuffled does in 99 of 100 shuffles (chance alone
// explains about (p - 1) / (n - 1) of it).
int motion_period(const std::vector<double>& x, int max_period = 4);

// The mean with its 95 % interval from the means of batches of whole periods, each batch at least
// 2 g cycles long (g the statistical inefficiency) so that the batch means are nearly independent,
// about 10 batches where the series is long enough, at least 4 (the t quantile for their count);
// widened to the autocorrelation-corrected interval t sqrt(s^2 g / N) where that is wider.
// half_width < 0 when the series is too short for 4 batches.
struct MeanInterval {
  double mean = 0, half_width = -1;
  int batches = 0;
  double effective_samples = 0;  // N / g
};
MeanInterval batch_means_interval(const std::vector<double>& x, int period = 1);

// Two levels: the series' values split in two groups (1-D 2-means) whose centres lie at least
// `separation` pooled standard deviations apart, each holding >= 10 % of the cycles, and held for
// runs of cycles (fewer than half the changes of level that independent draws would make).
struct Levels {
  bool two_levels = false;
  double low = 0, high = 0;  // the groups' means
  double fraction_high = 0;  // share of the cycles in the high group
  double separation_sd = 0;  // |high - low| / pooled within-group sd
};
Levels level_split(const std::vector<double>& x, double separation = 4.0);

// The 97.5 % quantile of Student's t with nu degrees of freedom (nu >= 1).
double student_t_975(int nu);

}  // namespace rheomap
