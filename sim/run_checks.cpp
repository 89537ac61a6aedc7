#include "sim/run_checks.hpp"

#include <algorithm>
#include <cmath>

#include "sim/cycle_books.hpp"
#include "sim/energy_watch.hpp"
#include "sim/time_step.hpp"

namespace rheomap {

void finish_result(const Scene& s, const System& sys, double lift_one_diameter_J, long frames, RunResult& r) {
  r.totals = sys.ledger;
  r.max_overlap_over_d = std::max(r.max_overlap_over_d, sys.ledger.max_overlap_over_d);
  r.max_wall_overlap_over_d = std::max(r.max_wall_overlap_over_d, sys.ledger.max_wall_overlap_over_d);
  r.totals.max_overlap_over_d = r.max_overlap_over_d;
  r.totals.max_wall_overlap_over_d = r.max_wall_overlap_over_d;
  r.max_pair_overlap_over_d = std::max(r.max_pair_overlap_over_d, sys.ledger.max_pair_overlap_over_d);
  r.totals.max_pair_overlap_over_d = r.max_pair_overlap_over_d;
  r.energy_balance_residual =
      balance_residual(r.stored_start, r.stored_end, r.totals, std::max(r.max_kinetic_J, lift_one_diameter_J));
  if (s.host.present()) {
    const HostMotion& m = sys.box.motion;
    r.host_end = m;
    const double change_J = r.host_stored_end_J - r.host_stored_start_J;
    const double scale_J = std::max({std::fabs(m.drive_work_J), r.host_stored_start_J, r.host_stored_end_J});
    r.host_balance_residual = scale_J > 0 ? std::fabs(change_J - m.drive_work_J + m.damping_J - m.particle_work_J) / scale_J : 0;
  }
  r.frames = frames;
  r.recorded_cycles = static_cast<int>(frames / s.recording.frames_per_cycle);
  // A failed run's mean over the cycles it was to record.
  r.dissipated_per_cycle_J = mean_recorded_wall_work_J(r.cycles, r.status == "ok" ? r.recorded_cycles : s.drive.record_cycles);

  // Hertz's largest overlap at the largest impact speeds seen, scaled and real moduli.
  // Each kind of contact at its own largest impact speed (a binary-impact check, strict) ...
  const HertzOverlap own =
      hertz_overlap_over_d(s, s.numerics.stiffness_scale, r.totals.max_pair_impact_m_s, r.totals.max_wall_impact_m_s);
  r.hertz_pair_overlap_over_d = own.pair_over_d;
  r.hertz_wall_overlap_over_d = own.wall_over_d;
  // ... and the bound the summary states: the scene's materials (the softer pairing) at the
  // largest impact speed any contact saw. A landing bed presses its bottom layer into the floor
  // with the momentum of the column above, which no binary impact at the wall's own speed gives.
  const double fastest = std::max(r.totals.max_pair_impact_m_s, r.totals.max_wall_impact_m_s);
  r.hertz_overlap_over_d = hertz_overlap_over_d(s, s.numerics.stiffness_scale, fastest, fastest).largest();
  r.hertz_overlap_real_over_d = hertz_overlap_over_d(s, 1.0, fastest, fastest).largest();
}

}  // namespace rheomap
