#include "sim/energy_watch.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace rheomap {
namespace {

// A state that no further step can mend: NaN or a sphere outside the box.
std::string broken_state(const System& sys) {
  const double zb = sys.box.synced_z_m(sys.t_s);
  for (std::size_t k = 0; k < sys.p.n; ++k) {
    const double x = sys.p.x[k], y = sys.p.y[k], z = sys.p.z[k] - zb;
    if (!std::isfinite(x) || !std::isfinite(y) || !std::isfinite(z) || !std::isfinite(sys.p.vx[k]) ||
        !std::isfinite(sys.p.vy[k]) || !std::isfinite(sys.p.vz[k]))
      return "a sphere's state became NaN at t = " + std::to_string(sys.t_s) +
             " s; use a smaller time step (numerics.step_scale) or stiffer spheres (numerics.stiffness_scale)";
    const Vec3 L = sys.box.size_m;
    if (x < 0 || y < 0 || z < 0 || x > L.x || y > L.y || z > L.z)
      return "a sphere left the box at t = " + std::to_string(sys.t_s) +
             " s; use a smaller time step or stiffer walls (numerics.stiffness_scale)";
  }
  return "";
}

}  // namespace

std::string overlap_failure(const Scene& s, const System& sys) {
  if (!(sys.ledger.max_overlap_over_d > s.numerics.max_overlap_over_d)) return "";
  // At the automatic scale the app runs again stiffer (sim/stiffness_raise.hpp) up to the raise's cap.
  const char* remedy = s.numerics.stiffness_scale >= 1
                           ? "the contacts already have the materials' real moduli (raise numerics.max_overlap_over_d to "
                             "accept it)"
                       : s.numerics.stiffness_automatic
                           ? "raise numerics.max_stiffness_raise (the automatic scale is raised up to it after such a stop) "
                             "or use a smaller numerics.overlap_target_over_d"
                           : "raise numerics.stiffness_scale (or leave it automatic, 0)";
  // Scaled contacts are too soft for the drive; the real moduli are what they are.
  const char* why = s.numerics.stiffness_scale >= 1 ? "the drive presses the spheres that hard" : "the contacts are too soft for this drive";
  char b[480];
  std::snprintf(b, sizeof b, "an overlap reached %.3g %% of d at t = %.6f s, beyond numerics.max_overlap_over_d = %g %%: %s; %s",
                100 * sys.ledger.max_overlap_over_d, sys.t_s, 100 * s.numerics.max_overlap_over_d, why, remedy);
  return b;
}

std::string EnergyWatch::sample(const Scene& s, const System& sys, const DriveSchedule& d, long step, DriveLoop& loop,
                                RunResult& r, RunFileWriter* file) const {
  const StoredEnergy e = sys.stored_energy();
  if (step == 0) r.stored_start = e;
  r.stored_end = e;
  if (s.host.present()) {
    const double host_J = sys.box.motion.stored_J(s.host, sys.box.omega(), sys.t_s);
    if (step == 0) r.host_stored_start_J = host_J;
    r.host_stored_end_J = host_J;
  }
  r.max_kinetic_J = std::max(r.max_kinetic_J, e.kinetic_J + e.rotational_J);
  if (file) file->append_energy({sys.t_s, sys.box.synced_z_m(sys.t_s), sys.box.synced_vz_m_s(sys.t_s), e, sys.ledger});
  if (s.host.present()) loop.host_fit.add(sys.t_s, sys.box.synced_z_m(sys.t_s), sys.box.omega());
  // The floor's mean force since the last sample: the smallest of the cycle tells a flight.
  const double floor_impulse_Ns = sys.ledger.wall_impulse_Ns[kFloorWall].z;
  if (loop.floor_sampled && sys.t_s > loop.floor_sample_t_s)
    loop.min_floor_force_N =
        std::min(loop.min_floor_force_N, (floor_impulse_Ns - loop.floor_sample_impulse_Ns) / (sys.t_s - loop.floor_sample_t_s));
  loop.floor_sample_t_s = sys.t_s, loop.floor_sample_impulse_Ns = floor_impulse_Ns, loop.floor_sampled = true;
  loop.next_sample = d.step_at(d.t_start + ++loop.sample_index * d.period / s.recording.energy_samples_per_cycle);
  std::string broken = broken_state(sys);
  const double running = balance_residual(r.stored_start, e, sys.ledger, std::max(r.max_kinetic_J, lift_one_diameter_J));
  if (running > r.max_running_residual) r.max_running_residual = running, r.max_running_residual_t_s = sys.t_s;
  if (broken.empty() && running > s.numerics.max_energy_residual) {
    char b[320];
    std::snprintf(b, sizeof b,
                  "the energy ledger no longer closes at t = %.6f s: residual %.3g, above numerics.max_energy_residual = %g; "
                  "the contacts are not resolved: use a smaller time step (numerics.step_scale, or numerics.dt_s "
                  "where it is set)",
                  sys.t_s, running, s.numerics.max_energy_residual);
    broken = b;
  }
  return broken;
}

double balance_residual(const StoredEnergy& a, const StoredEnergy& b, const EnergyLedger& L, double scale_J) {
  const double scale = std::max(std::fabs(L.wall_work_J), scale_J);
  if (scale <= 0) return 0;
  return std::fabs(b.total_J() - a.total_J() - L.wall_work_J + L.dissipated_J() - L.tangential_stiffening_J) / scale;
}

}  // namespace rheomap
