#pragma once
// Coarse-graining kernel: a 2-D Gaussian of width w on the (x, z) plane, cut at 3w.
#include <cmath>
#include <numbers>

namespace rheomap::cg {

struct GaussianKernel {
  double width_m;
  double cutoff_m() const { return 3.0 * width_m; }
  // Unnormalised weight at squared distance r2; each sphere's weights are normalised over the
  // cells inside the box, so the cut tail and the part beyond a wall are put back where it lies.
  double weight(double r2) const { return r2 < 9.0 * width_m * width_m ? std::exp(-0.5 * r2 / (width_m * width_m)) : 0.0; }
};

// Lucy's polynomial kernel of cutoff c (smooth, compact; MercuryCG offers it too). Any kernel
// with weight(r2) and cutoff_m() serves CoarseGrainer.
struct LucyKernel {
  double cutoff;
  double cutoff_m() const { return cutoff; }
  double weight(double r2) const {
    if (r2 >= cutoff * cutoff) return 0.0;
    const double q = std::sqrt(r2) / cutoff;
    return (1 + 3 * q) * (1 - q) * (1 - q) * (1 - q);
  }
};

}  // namespace rheomap::cg
