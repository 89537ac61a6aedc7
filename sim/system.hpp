#pragma once
// The DEM system: particles, walls and contact laws advanced by leapfrog
// (the paper's eqs. 2-3): v(t+dt/2) = v(t-dt/2) + F(t)/m dt, x(t+dt) = x(t) + v(t+dt/2) dt.
// Velocity-dependent forces use v(t) estimated as v(t-dt/2) + a(t-dt) dt/2.
#include "contact_law.hpp"
#include "container.hpp"
#include "energy_ledger.hpp"
#include "neighbour_list.hpp"
#include "particles.hpp"

namespace rheomap {

// Which terms run (DESIGN.md section 3): nothing else is computed.
struct ActiveTerms {
  bool tangential = true;
  bool rolling = true;
  bool rotation() const { return tangential || rolling; }
};

class System {
 public:
  Particles p;
  Container box;
  ContactLaw pair_law, wall_law;
  ActiveTerms terms;
  Vec3 gravity_m_s2;
  double dt_s = 0;
  double t_s = 0;  // time of the current positions
  NeighbourList nlist;
  EnergyLedger ledger;
  long steps = 0;

  // Forces at t, then the kick to v(t+dt/2). Between this and drift() the state
  // is synchronised at t (see synced_*).
  void forces_and_kick();
  void drift();
  void step() {
    forces_and_kick();
    drift();
  }

  // Between forces_and_kick() and drift(): velocity at t of particle slot k.
  Vec3 synced_velocity(std::size_t k) const;
  Vec3 synced_angular_velocity(std::size_t k) const;
  StoredEnergy stored_energy() const;  // valid between forces_and_kick() and drift()
  double total_mass_kg() const;

 private:
  template <bool Tangential, bool Rolling>
  void compute_forces();
  double elastic_J_ = 0;  // stored contact energy at t, summed in compute_forces
  bool check_list_ = true;  // false when the last drift moved no particle half a skin
};

}  // namespace rheomap
