#pragma once
// The DEM system: particles, walls and contact laws advanced by leapfrog
// (the paper's eqs. 2-3): v(t+dt/2) = v(t-dt/2) + F(t)/m dt, x(t+dt) = x(t) + v(t+dt/2) dt.
// Velocity-dependent forces use v(t) estimated as v(t-dt/2) + (2 a(t-dt) - a(t-2dt)) dt/2.
#include "sim/contact_batch.hpp"
#include "sim/contact_law.hpp"
#include "sim/container.hpp"
#include "sim/energy_ledger.hpp"
#include "sim/neighbour_list.hpp"
#include "sim/particles.hpp"

namespace rheomap {

// Which terms run (docs/design.md section 3): nothing else is computed.
struct ActiveTerms {
  bool tangential = true;
  bool rolling = true;
  bool rotation() const { return tangential || rolling; }
};

// The cores this process may run on (OpenMP's count; 1 without OpenMP).
int available_cores();
// Threads for a run of this many spheres when none are asked for: every core from
// kThreadedParticles on, else one (below it the threads' overhead eats their gain; docs/performance.md).
constexpr std::size_t kThreadedParticles = 10000;
int automatic_threads(std::size_t particles);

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
  // OpenMP threads for the forces, kick and drift. The result depends on the count only through
  // the order of a few sums (round-off); for one count it is repeatable.
  int threads = 1;
  // Thread t owns slots [thread_bounds[t], thread_bounds[t+1]), split at list build
  // thread_bounds_build from the state then; a checkpoint keeps both, so a resumed run sums in
  // the same order as one never stopped.
  std::vector<std::size_t> thread_bounds;
  long thread_bounds_build = -1;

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
  // One thread's share of a force evaluation: forces on particles past its range, and sums.
  struct ForcePartial {
    std::vector<double> fx, fy, fz, tx, ty, tz, rtx, rty, rtz;
    std::size_t overflow_end = 0;  // one past the last slot written above
    ContactPower<double> power;
    ContactBatch batch;  // the contacts on their way through the law
    double elastic_J = 0, wall_work_J = 0, wall_force_z_N = 0;
    double wall_work_by_wall_J[kWalls] = {};
    Vec3 wall_impulse_Ns[kWalls] = {};
    double max_pair_overlap_over_d = 0, max_wall_overlap_over_d = 0, max_pair_impact_m_s = 0, max_wall_impact_m_s = 0;
  };
  template <bool Tangential, bool Rolling>
  void compute_forces();
  template <bool Tangential, bool Rolling>
  void forces_on_range(std::size_t lo, std::size_t hi, ForcePartial& part);
  void split_ranges();
  void size_parts();
  std::vector<ForcePartial> parts_;
  double elastic_J_ = 0;                    // stored contact energy at t, summed in compute_forces
  double wall_force_z_N_ = 0;               // the walls' force on the particles at t, along z
  std::vector<double> range_rolling_work_;  // of each thread's range, in forces_and_kick
  bool check_list_ = true;                  // false when the last drift moved no particle half a skin
};

}  // namespace rheomap
