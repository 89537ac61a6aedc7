#include "maps/analysis/roll_modes.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace rheomap {

std::array<std::complex<double>, 5> roll_modes(const std::vector<cg::Fields>& bins, const std::vector<char>& rows, int i_lo,
                                               int i_hi) {
  std::array<std::complex<double>, 5> sum{};
  int used_bins = 0;
  const int span = i_hi - i_lo;
  for (const auto& b : bins) {
    const int nx = b.cells.nx;
    std::array<std::complex<double>, 5> m{};
    int used_rows = 0;
    for (int k = 0; k < b.cells.nz; ++k) {
      if (!rows[k]) continue;
      double mean = 0;
      for (int i = i_lo; i < i_hi; ++i) mean += b.vz_m_s[k * nx + i] / span;
      if (std::isnan(mean)) continue;  // a hole in the row: this bin never filled it
      std::array<std::complex<double>, 5> row{};
      for (int i = i_lo; i < i_hi; ++i)
        for (int q = 1; q <= 4; ++q)
          row[q] += (b.vz_m_s[k * nx + i] - mean) * std::polar(1.0, -2 * std::numbers::pi * q * (i - i_lo + 0.5) / span);
      for (int q = 1; q <= 4; ++q) m[q] += row[q] * (2.0 / span);
      ++used_rows;
    }
    if (!used_rows) continue;
    for (int q = 1; q <= 4; ++q) sum[q] += m[q] / double(used_rows);
    ++used_bins;
  }
  if (used_bins)
    for (auto& s : sum) s /= double(used_bins);
  return sum;
}

RollEstimate roll_estimate(const std::vector<std::array<std::complex<double>, 5>>& parts) {
  RollEstimate r;
  const double k = static_cast<double>(parts.size());
  if (parts.empty()) return r;
  double noise2 = 0;
  for (int q = 1; q <= 4; ++q) {
    std::complex<double> mean = 0;
    for (const auto& p : parts) mean += p[q] / k;
    r.amplitude_m_s = std::max(r.amplitude_m_s, std::abs(mean));
    double scatter = 0;
    for (const auto& p : parts) scatter += std::norm(p[q] - mean);
    if (parts.size() > 1) noise2 += scatter / (k - 1) / k / 4;  // the mean's variance, averaged over the modes
  }
  r.noise_m_s = std::sqrt(noise2);
  return r;
}

}  // namespace rheomap
