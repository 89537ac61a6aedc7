#pragma once
// The closed box and its motion: all six walls move together, either prescribed,
// z_box(t) = A sin(2 pi f t), or carried by a host structure (sim/host.hpp) that the particles push.
#include <cmath>

#include "sim/drive.hpp"
#include "sim/host.hpp"
#include "sim/vec3.hpp"

namespace rheomap {

struct Container {
  Vec3 size_m;
  double amplitude_m = 0;
  double frequency_hz = 0;
  HostSpec host;      // present(): the box rides the host, not the prescribed drive
  HostMotion motion;  // the host's state

  double omega() const { return drive::omega_rad_s(frequency_hz); }
  // The prescribed drive.
  double z_m(double t_s) const { return amplitude_m * std::sin(omega() * t_s); }
  double vz_m_s(double t_s) const { return amplitude_m * omega() * std::cos(omega() * t_s); }

  // The walls as the forces at t see them: where they are and move, and where they were at t - dt.
  struct Walls {
    double z_m, vz_m_s, z_before_m;
  };
  Walls walls(double t_s, double dt_s) const {
    if (host.present()) return {motion.z_m, motion.v_wall_m_s, motion.z_before_m};
    return {z_m(t_s), vz_m_s(t_s), z_m(t_s - dt_s)};
  }
  // The box at t between a step's kick and its drift, where the records and the books read it.
  double synced_z_m(double t_s) const { return host.present() ? motion.z_m : z_m(t_s); }
  double synced_vz_m_s(double t_s) const { return host.present() ? motion.v_synced_m_s : vz_m_s(t_s); }
};

}  // namespace rheomap
