#include "sim/stiffness_raise.hpp"

#include <algorithm>
#include <cmath>

namespace rheomap {

double stiffness_raise_for_rerun(const Scene& s, const RunResult& r) {
  const NumericsSpec& n = s.numerics;
  if (!r.overlap_stopped || !n.stiffness_automatic || n.stiffness_scale >= 1 || n.stiffness_raise >= n.max_stiffness_raise)
    return 0;
  const double seen_over_d = std::max(r.max_overlap_over_d, r.hertz_overlap_over_d);
  const double factor = std::max(kLeastStiffnessRaise, std::pow(seen_over_d / n.overlap_target_over_d, 2.5));
  double raise = n.stiffness_raise * factor;
  const double unit = std::pow(10.0, std::floor(std::log10(raise)) - 1);  // two figures, rounded up
  raise = std::ceil(raise / unit - 1e-9) * unit;
  raise = std::min({raise, n.max_stiffness_raise, 1.0 / n.automatic_stiffness_scale});
  return raise > n.stiffness_raise ? raise : 0.0;  // no higher: every rerun must be stiffer than the last
}

}  // namespace rheomap
