#include "sim/cycle_statistics.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <random>

namespace rheomap {
namespace {

double mean_of(const double* b, const double* e) { return std::accumulate(b, e, 0.0) / static_cast<double>(e - b); }

}  // namespace

WarmUpCut mser5_cut(const std::vector<double>& x) {
  constexpr std::size_t kBatch = 5;
  const std::size_t nb = x.size() / kBatch;
  if (nb < 2) return {0, false, false};  // too short to judge
  std::vector<double> b(nb);
  for (std::size_t j = 0; j < nb; ++j) b[j] = mean_of(x.data() + j * kBatch, x.data() + (j + 1) * kBatch);
  std::size_t best = 0;
  double best_value = INFINITY;
  for (std::size_t d = 0; 2 * d <= nb && d + 2 <= nb; ++d) {
    const double m = mean_of(b.data() + d, b.data() + nb);
    double ss = 0;
    for (std::size_t j = d; j < nb; ++j) ss += (b[j] - m) * (b[j] - m);
    const double value = ss / static_cast<double>((nb - d) * (nb - d));
    if (value < best_value) best_value = value, best = d;
  }
  const std::size_t start = best * kBatch;
  // What remains has no trend: its least-squares slope within 3 standard errors of 0, the error from
  // the residuals' variance and statistical inefficiency.
  const std::size_t n = x.size() - start;
  const double tm = 0.5 * static_cast<double>(n - 1), xm = mean_of(x.data() + start, x.data() + x.size());
  double sxx = 0, sxy = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const double dt = static_cast<double>(i) - tm;
    sxx += dt * dt, sxy += dt * (x[start + i] - xm);
  }
  const double slope = sxy / sxx;
  std::vector<double> residual(n);
  double var = 0;
  for (std::size_t i = 0; i < n; ++i) {
    residual[i] = x[start + i] - xm - slope * (static_cast<double>(i) - tm);
    var += residual[i] * residual[i];
  }
  var /= static_cast<double>(n - 2);
  const double slope_error = std::sqrt(var * statistical_inefficiency(residual) / sxx);
  return {start, true, std::fabs(slope) <= 3 * slope_error};
}

double statistical_inefficiency(const std::vector<double>& x) {
  const std::size_t n = x.size();
  if (n < 2) return 1;
  const double m = mean_of(x.data(), x.data() + n);
  double c0 = 0;
  for (double v : x) c0 += (v - m) * (v - m);
  c0 /= static_cast<double>(n);
  if (c0 <= 0) return 1;
  double g = 1;
  for (std::size_t t = 1; t < n - 1; ++t) {
    double c = 0;
    for (std::size_t i = 0; i + t < n; ++i) c += (x[i] - m) * (x[i + t] - m);
    c /= static_cast<double>(n - t) * c0;
    if (c <= 0) break;
    g += 2 * c * (1 - static_cast<double>(t) / static_cast<double>(n));
  }
  return std::max(1.0, g);
}

int motion_period(const std::vector<double>& x, int max_period) {
  const std::size_t n = x.size();
  if (n < 4) return 1;
  const double m = mean_of(x.data(), x.data() + n);
  double sst = 0;
  for (double v : x) sst += (v - m) * (v - m);
  if (sst <= 0) return 1;
  // The share of the variance that the means of each cycle phase explain.
  std::vector<double> explained(max_period + 1, 0.0);
  auto share = [&](const std::vector<double>& y, int p) {
    double ssb = 0;
    for (int k = 0; k < p; ++k) {
      double sum = 0;
      int count = 0;
      for (std::size_t i = k; i < n; i += p) sum += y[i], ++count;
      ssb += count * (sum / count - m) * (sum / count - m);
    }
    return ssb / sst;
  };
  for (int p = 2; p <= max_period && static_cast<std::size_t>(4 * p) <= n; ++p) explained[p] = share(x, p);
  const double most = *std::max_element(explained.begin(), explained.end());
  // A rhythm holds at least half the variance; a longer period that only repeats a shorter one
  // (4 after 2) explains no more than it; and chance does not explain as much (a fixed-seed
  // permutation test, so the answer is repeatable).
  constexpr double kRhythm = 0.5;
  constexpr int kShuffles = 100;
  for (int p = 2; p <= max_period; ++p) {
    if (!(explained[p] >= kRhythm && explained[p] >= 0.9 * most)) continue;
    std::mt19937_64 rng(12345);
    std::vector<double> y = x;
    int as_much = 0;
    for (int k = 0; k < kShuffles; ++k) {
      std::shuffle(y.begin(), y.end(), rng);
      as_much += share(y, p) >= explained[p];
    }
    if (as_much <= kShuffles / 100) return p;
  }
  return 1;
}

MeanInterval batch_means_interval(const std::vector<double>& x, int period) {
  MeanInterval r;
  const std::size_t n = x.size();
  if (n == 0) return r;
  r.mean = mean_of(x.data(), x.data() + n);
  constexpr std::size_t kBatches = 10, kFewest = 4;
  // The unit is a period of the motion: the means of whole periods, the last ones (the start is
  // nearest the warm-up).
  const std::size_t p = static_cast<std::size_t>(std::max(1, period)), m = n / p;
  if (m < 2) return r;
  std::vector<double> y(m);
  for (std::size_t k = 0; k < m; ++k) y[k] = mean_of(x.data() + n - (m - k) * p, x.data() + n - (m - k - 1) * p);
  const double g = statistical_inefficiency(y);
  r.effective_samples = static_cast<double>(m) / g * static_cast<double>(p);
  const std::size_t length = std::max<std::size_t>({1, m / kBatches, static_cast<std::size_t>(std::ceil(2 * g))});
  const std::size_t nb = m / length;
  if (nb < kFewest) return r;
  const std::size_t first = m - nb * length;
  std::vector<double> b(nb);
  for (std::size_t j = 0; j < nb; ++j) b[j] = mean_of(y.data() + first + j * length, y.data() + first + (j + 1) * length);
  const double mb = mean_of(b.data(), b.data() + nb);
  double ss = 0;
  for (double v : b) ss += (v - mb) * (v - mb);
  r.mean = mb;
  r.batches = static_cast<int>(nb);
  const double batch_width =
      student_t_975(static_cast<int>(nb) - 1) * std::sqrt(ss / static_cast<double>(nb - 1) / static_cast<double>(nb));
  // And from the autocorrelation of the same periods: the wider of the two, since either alone is
  // too narrow in short correlated series (batch means still correlated, g underestimated).
  double var = 0;
  for (std::size_t k = first; k < m; ++k) var += (y[k] - mb) * (y[k] - mb);
  const double used = static_cast<double>(m - first);
  var /= used - 1;
  const int nu = std::max(1, static_cast<int>(used / g) - 1);
  r.half_width = std::max(batch_width, student_t_975(nu) * std::sqrt(var * g / used));
  return r;
}

Levels level_split(const std::vector<double>& x, double separation) {
  Levels r;
  const std::size_t n = x.size();
  if (n < 10) return r;
  std::vector<double> s = x;
  std::sort(s.begin(), s.end());
  // The best split of the sorted values into a low and a high group (1-D 2-means is a cut).
  std::vector<double> prefix(n + 1, 0.0), prefix2(n + 1, 0.0);
  for (std::size_t i = 0; i < n; ++i) prefix[i + 1] = prefix[i] + s[i], prefix2[i + 1] = prefix2[i] + s[i] * s[i];
  auto ss = [&](std::size_t a, std::size_t b) {
    const double sum = prefix[b] - prefix[a];
    return prefix2[b] - prefix2[a] - sum * sum / static_cast<double>(b - a);
  };
  const std::size_t fewest = std::max<std::size_t>(2, (n + 9) / 10);
  std::size_t cut = 0;
  double best = INFINITY;
  for (std::size_t k = fewest; k + fewest <= n; ++k)
    if (const double w = ss(0, k) + ss(k, n); w < best) best = w, cut = k;
  if (cut == 0) return r;
  r.low = (prefix[cut] - prefix[0]) / static_cast<double>(cut);
  r.high = (prefix[n] - prefix[cut]) / static_cast<double>(n - cut);
  r.fraction_high = static_cast<double>(n - cut) / static_cast<double>(n);
  const double sd = std::sqrt(std::max(0.0, best) / static_cast<double>(n - 2));
  if (!(r.high > r.low)) return r;  // one value throughout: one level
  r.separation_sd = sd > 0 ? (r.high - r.low) / sd : INFINITY;
  // Held for runs of cycles: independent draws would change level 2 f (1 - f) (n - 1) times.
  const double threshold = 0.5 * (r.low + r.high);
  int changes = 0;
  for (std::size_t i = 1; i < n; ++i) changes += (x[i] > threshold) != (x[i - 1] > threshold);
  const double independent = 2 * r.fraction_high * (1 - r.fraction_high) * static_cast<double>(n - 1);
  r.two_levels = r.separation_sd >= separation && changes < 0.5 * independent;
  return r;
}

double student_t_975(int nu) {
  static const double table[] = {12.706, 4.303, 3.182, 2.776, 2.571, 2.447, 2.365, 2.306, 2.262, 2.228,
                                 2.201,  2.179, 2.160, 2.145, 2.131, 2.120, 2.110, 2.101, 2.093, 2.086,
                                 2.080,  2.074, 2.069, 2.064, 2.060, 2.056, 2.052, 2.048, 2.045, 2.042};
  if (nu < 1) nu = 1;
  if (nu <= 30) return table[nu - 1];
  // Cornish-Fisher about the normal quantile, within 1e-3 from 30 degrees of freedom on.
  const double z = 1.959964, n = nu;
  return z + (z * z * z + z) / (4 * n) + (5 * std::pow(z, 5) + 16 * z * z * z + 3 * z) / (96 * n * n);
}

}  // namespace rheomap
