#include "sim/cycle_books.hpp"

#include <algorithm>
#include <cmath>

namespace rheomap {
namespace {

EnergyLedger minus(const EnergyLedger& a, const EnergyLedger& b) {
  EnergyLedger d = a;
  d.wall_work_J -= b.wall_work_J;
  d.normal_damping_J -= b.normal_damping_J;
  d.tangential_damping_J -= b.tangential_damping_J;
  d.sliding_J -= b.sliding_J;
  d.rolling_J -= b.rolling_J;
  d.tangential_stiffening_J -= b.tangential_stiffening_J;
  for (int w = 0; w < kWalls; ++w) {
    d.wall_work_by_wall_J[w] -= b.wall_work_by_wall_J[w];
    d.wall_impulse_Ns[w] -= b.wall_impulse_Ns[w];
  }
  return d;
}

}  // namespace

void close_cycle(System& sys, const DriveSchedule& d, double weight_N, DriveLoop& loop, RunResult& r, RunFileWriter* file) {
  const EnergyLedger c_d = minus(sys.ledger, loop.at_cycle_start);
  const double floor_over_weight = weight_N > 0 && std::isfinite(loop.min_floor_force_N) ? loop.min_floor_force_N / weight_N : 0;
  CycleRecord c{loop.cycle,           d.t_start + loop.cycle * d.period, c_d.wall_work_J,
                c_d.normal_damping_J, c_d.tangential_damping_J,          c_d.sliding_J,
                c_d.rolling_J,        sys.ledger.max_overlap_over_d,     floor_over_weight};
  loop.min_floor_force_N = INFINITY;
  // The cycle's energy samples, its closing one included (sampled before the close in the same step).
  if (loop.host_fit.samples > 0 && !loop.host_fit.solve(c.host_amplitude_m, c.host_lag_rad))
    c.host_amplitude_m = c.host_lag_rad = NAN;
  loop.host_fit = {};
  r.cycles.push_back(c);
  if (file) file->append_cycle(c);
  r.max_overlap_over_d = std::max(r.max_overlap_over_d, sys.ledger.max_overlap_over_d);
  r.max_wall_overlap_over_d = std::max(r.max_wall_overlap_over_d, sys.ledger.max_wall_overlap_over_d);
  sys.ledger.max_overlap_over_d = 0;  // per-cycle maxima
  r.max_pair_overlap_over_d = std::max(r.max_pair_overlap_over_d, sys.ledger.max_pair_overlap_over_d);
  sys.ledger.max_wall_overlap_over_d = 0;
  sys.ledger.max_pair_overlap_over_d = 0;
  loop.at_cycle_start = sys.ledger;
  loop.next_cycle = d.step_at(d.t_start + ++loop.cycle * d.period + d.period);
}

double mean_recorded_wall_work_J(const std::vector<CycleRecord>& cycles, int recorded_cycles) {
  double w = 0;
  int nc = 0;
  for (const auto& c : cycles)
    if (c.index >= static_cast<int>(cycles.size()) - recorded_cycles) {
      w += c.wall_work_J;
      ++nc;
    }
  return nc ? w / nc : 0;
}

}  // namespace rheomap
