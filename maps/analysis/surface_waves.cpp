#include "maps/analysis/surface_waves.hpp"

#include <algorithm>
#include <complex>
#include <numbers>

namespace rheomap {

double largest_mode(const std::vector<double>& row) {
  const std::size_t n = row.size();
  double best = 0;
  for (int k = 1; k <= 4 && static_cast<std::size_t>(2 * k) < n; ++k) {
    std::complex<double> s = 0;
    for (std::size_t i = 0; i < n; ++i) s += row[i] * std::polar(1.0, -2 * std::numbers::pi * k * (i + 0.5) / n);
    best = std::max(best, 2.0 * std::abs(s) / n);
  }
  return best;
}

double wave_amplitude(std::vector<std::vector<double>> heights) {
  if (heights.empty()) return 0;
  const std::size_t n = heights.front().size();
  std::vector<double> shape(n, 0.0);
  for (const auto& h : heights)
    for (std::size_t i = 0; i < n; ++i) shape[i] += h[i] / heights.size();
  double sum = 0;
  for (auto& h : heights) {
    for (std::size_t i = 0; i < n; ++i) h[i] -= shape[i];
    sum += largest_mode(h);
  }
  return sum / heights.size();
}

}  // namespace rheomap
