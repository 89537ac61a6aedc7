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

}  // namespace rheomap::cg
