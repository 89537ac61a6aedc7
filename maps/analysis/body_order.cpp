#include "maps/analysis/body_order.hpp"

#include <algorithm>
#include <cmath>
#include <complex>
#include <numbers>

namespace rheomap {

double sphere_slab_volume_m3(double r, double c, double a, double b) {
  const double lo = std::max(a - c, -r), hi = std::min(b - c, r);
  if (hi <= lo) return 0;
  auto F = [r](double u) { return r * r * u - u * u * u / 3; };  // the integral of the section pi (r^2 - u^2)
  return std::numbers::pi * (F(hi) - F(lo));
}

BodyOrderSums::BodyOrderSums(const std::vector<double>& radius_m, double length_m, double height_m, double floor_area_m2,
                             int bins)
    : radius_(radius_m), length_m_(length_m), height_m_(height_m), area_m2_(floor_area_m2) {
  mass_.resize(radius_.size());
  double dsum = 0;
  for (std::size_t k = 0; k < radius_.size(); ++k) {
    mass_[k] = 4.0 / 3.0 * std::numbers::pi * std::pow(radius_[k], 3);
    total_mass_ += mass_[k];
    dsum += 2 * radius_[k];
  }
  d_m_ = radius_.empty() ? 0 : dsum / static_cast<double>(radius_.size());
  floor_ = lid_ = Layer{std::vector<double>(bins, 0.0), std::vector<int>(bins, 0)};
}

void BodyOrderSums::add(const RunFrame& f, int bin) {
  const std::size_t n = radius_.size();
  if (n == 0) {  // an empty box (a host alone): no bed to measure, no size to make columns of
    ++frames_, ++floor_.frames[bin], ++lid_.frames[bin];
    return;
  }
  double px = 0, py = 0, pz = 0;
  for (std::size_t k = 0; k < n; ++k)
    px += mass_[k] * f.velocity[3 * k], py += mass_[k] * f.velocity[3 * k + 1], pz += mass_[k] * f.velocity[3 * k + 2];
  const double vx = px / total_mass_, vy = py / total_mass_, vz = pz / total_mass_;
  collective_J_ += 0.5 * total_mass_ * (vx * vx + vy * vy + vz * vz);
  double floor_v = 0, lid_v = 0;
  for (std::size_t k = 0; k < n; ++k) {
    const double ux = f.velocity[3 * k] - vx, uy = f.velocity[3 * k + 1] - vy, uz = f.velocity[3 * k + 2] - vz;
    fluctuation_J_ += 0.5 * mass_[k] * (ux * ux + uy * uy + uz * uz);
    const double z = f.position[3 * k + 2] - f.box_z_m;  // above the floor
    if (z < d_m_ + radius_[k]) floor_v += sphere_slab_volume_m3(radius_[k], z, 0, d_m_);
    if (z > height_m_ - d_m_ - radius_[k]) lid_v += sphere_slab_volume_m3(radius_[k], z, height_m_ - d_m_, height_m_);
  }
  // The columns' mean vertical velocities and their largest mode along x.
  const int nc = std::max(4, static_cast<int>(length_m_ / (2 * d_m_)));
  std::vector<double> pz_col(nc, 0.0), m_col(nc, 0.0);
  for (std::size_t k = 0; k < n; ++k) {
    const int i = std::clamp(static_cast<int>(f.position[3 * k] / length_m_ * nc), 0, nc - 1);
    pz_col[i] += mass_[k] * f.velocity[3 * k + 2], m_col[i] += mass_[k];
  }
  double mean = 0;
  int filled = 0;
  for (int i = 0; i < nc; ++i)
    if (m_col[i] > 0) mean += pz_col[i] / m_col[i], ++filled;
  mean = filled ? mean / filled : 0.0;
  double largest = 0;
  for (int q = 1; q <= 4; ++q) {
    std::complex<double> a = 0;
    for (int i = 0; i < nc; ++i)
      if (m_col[i] > 0) a += (pz_col[i] / m_col[i] - mean) * std::polar(1.0, -2 * std::numbers::pi * q * (i + 0.5) / nc);
    largest = std::max(largest, 2 * std::abs(a) / nc);
  }
  wave2_ += largest * largest, ++frames_;
  const double layer_m3 = area_m2_ * d_m_;
  floor_.sum[bin] += floor_v / layer_m3, ++floor_.frames[bin];
  lid_.sum[bin] += lid_v / layer_m3, ++lid_.frames[bin];
}

double BodyOrderSums::collective_motion() const {
  // A rigid body has no fluctuations at all: a large finite ratio (JSON has no infinity).
  return collective_J_ > 0 ? collective_J_ / std::max(fluctuation_J_, 1e-12 * collective_J_) : 0.0;
}

double BodyOrderSums::densest(const Layer& l) {
  double best = 0;
  for (std::size_t b = 0; b < l.sum.size(); ++b)
    if (l.frames[b] > 0) best = std::max(best, l.sum[b] / l.frames[b]);
  return best;
}

}  // namespace rheomap
