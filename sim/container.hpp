#pragma once
// The closed box and its drive: all six walls move together, z_box(t) = A sin(2 pi f t).
#include <cmath>

#include "sim/drive.hpp"
#include "sim/vec3.hpp"

namespace rheomap {

struct Container {
  Vec3 size_m;
  double amplitude_m = 0;
  double frequency_hz = 0;

  double omega() const { return drive::omega_rad_s(frequency_hz); }
  double z_m(double t_s) const { return amplitude_m * std::sin(omega() * t_s); }
  double vz_m_s(double t_s) const { return amplitude_m * omega() * std::cos(omega() * t_s); }
};

}  // namespace rheomap
