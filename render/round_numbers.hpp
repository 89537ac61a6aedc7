#pragma once
// Round numbers for what a picture labels (ticks, a scale bar, an arrow's key): 1, 2 or 5 x 10^n.
#include <cmath>

namespace rheomap::render {

// The smallest 1, 2 or 5 x 10^n at or above v > 0 (a tick step covering a range).
inline double one_two_five_at_least(double v) {
  const double p10 = std::pow(10.0, std::floor(std::log10(v)));
  return v / p10 <= 1 ? p10 : v / p10 <= 2 ? 2 * p10 : v / p10 <= 5 ? 5 * p10 : 10 * p10;
}

// The largest 1, 2 or 5 x 10^n at or below v > 0 (a length or speed that fits what it stands for).
inline double one_two_five_at_most(double v) {
  const double p10 = std::pow(10.0, std::floor(std::log10(v)));
  return v / p10 >= 5 ? 5 * p10 : v / p10 >= 2 ? 2 * p10 : p10;
}

}  // namespace rheomap::render
