#pragma once
// The energy ledger: work of the walls and dissipation by channel, accumulated
// every step, and the stored energies evaluated at synchronised times.
#include <array>

#include "sim/particles.hpp"

namespace rheomap {

struct EnergyLedger {
  double wall_work_J = 0;
  double normal_damping_J = 0;
  double tangential_damping_J = 0;
  double sliding_J = 0;
  double rolling_J = 0;
  double tangential_stiffening_J = 0;  // signed: energy the Mindlin springs gain by stiffening
  std::array<double, kWalls> wall_work_by_wall_J{};
  std::array<Vec3, kWalls> wall_impulse_Ns{};  // impulse of each wall on the particles
  double max_overlap_over_d = 0;
  double max_pair_overlap_over_d = 0;
  double max_wall_overlap_over_d = 0;
  double max_pair_impact_m_s = 0;  // largest normal approach speed seen in a contact
  double max_wall_impact_m_s = 0;

  double dissipated_J() const { return normal_damping_J + tangential_damping_J + sliding_J + rolling_J; }
};

struct StoredEnergy {
  double kinetic_J = 0;
  double rotational_J = 0;
  double gravitational_J = 0;
  double elastic_J = 0;
  double total_J() const { return kinetic_J + rotational_J + gravitational_J + elastic_J; }
};

}  // namespace rheomap
