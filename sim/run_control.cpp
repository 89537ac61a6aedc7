#include "sim/run_control.hpp"

#include <algorithm>
#include <cmath>

#include "sim/harmonic_fit.hpp"

namespace rheomap {

const char* stop_reason_name(StopReason r) {
  switch (r) {
    case StopReason::Running: return "running";
    case StopReason::Fixed: return "fixed";
    case StopReason::Converged: return "converged";
    case StopReason::Solid: return "solid";
    case StopReason::Maximum: return "maximum";
    case StopReason::Failed: return "failed";
  }
  return "running";
}

CycleSeries cycle_series(const std::vector<double>& work, double reference_energy_J) {
  CycleSeries c;
  c.cycles = static_cast<int>(work.size());
  const WarmUpCut cut = mser5_cut(work);
  c.stationary_from_cycle = static_cast<int>(cut.start);
  c.stationary = cut.stationary;
  c.stationarity_judged = cut.judged;
  const std::vector<double> window(work.begin() + static_cast<long>(cut.start), work.end());
  c.period_cycles = motion_period(window);
  c.wall_work_J = batch_means_interval(window, c.period_cycles);
  c.levels = level_split(window);
  if (reference_energy_J > 0 && !window.empty()) {
    c.psi = c.wall_work_J.mean / reference_energy_J;
    if (c.wall_work_J.half_width >= 0) c.psi_half_width = c.wall_work_J.half_width / reference_energy_J;
  }
  return c;
}

bool resting_bed(const std::vector<CycleRecord>& cycles, double reference_energy_J, double psi_floor) {
  if (reference_energy_J <= 0 || cycles.size() < static_cast<std::size_t>(kRestingCycles) + 2) return false;
  return std::all_of(cycles.end() - kRestingCycles, cycles.end(), [&](const CycleRecord& c) {
    return c.min_floor_force_over_weight > kFlightForceOverWeight && std::fabs(c.wall_work_J) < psi_floor * reference_energy_J;
  });
}

double psi_tolerance(const RunControlSpec& rc, double psi) { return std::max(rc.tolerance * std::fabs(psi), rc.psi_floor); }

bool psi_converged(const CycleSeries& c, const RunControlSpec& rc) {
  return c.stationarity_judged && c.stationary && c.cycles - c.stationary_from_cycle >= rc.min_stationary_cycles &&
         !c.levels.two_levels && c.psi && c.psi_half_width && *c.psi_half_width <= psi_tolerance(rc, *c.psi);
}

namespace {
bool host_response_known(const SteadyResponse& a, const RunControlSpec& rc) {
  return a.stationary() && a.stationary_cycles() >= rc.min_stationary_cycles && a.amplitude_m.half_width >= 0 &&
         a.amplitude_m.half_width <= rc.tolerance * std::fabs(a.amplitude_m.mean);
}
}  // namespace

StopReason judge_host_stop(const std::vector<CycleRecord>& cycles, const RunControlSpec& rc) {
  if (static_cast<int>(cycles.size()) < rc.min_stationary_cycles) return StopReason::Running;
  std::vector<double> x(cycles.size()), lag(cycles.size());
  std::transform(cycles.begin(), cycles.end(), x.begin(), [](const CycleRecord& c) { return c.host_amplitude_m; });
  std::transform(cycles.begin(), cycles.end(), lag.begin(), [](const CycleRecord& c) { return c.host_lag_rad; });
  return host_response_known(steady_response_of(x, lag), rc) ? StopReason::Converged : StopReason::Running;
}

StopReason judge_stop(const std::vector<CycleRecord>& cycles, double reference_energy_J, const RunControlSpec& rc) {
  if (resting_bed(cycles, reference_energy_J, rc.psi_floor)) return StopReason::Solid;
  if (static_cast<int>(cycles.size()) < rc.min_stationary_cycles) return StopReason::Running;
  std::vector<double> work(cycles.size());
  std::transform(cycles.begin(), cycles.end(), work.begin(), [](const CycleRecord& c) { return c.wall_work_J; });
  return psi_converged(cycle_series(work, reference_energy_J), rc) ? StopReason::Converged : StopReason::Running;
}

}  // namespace rheomap
