#include "maps/analysis/damping.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>

#include "sim/drive.hpp"
#include "sim/h5.hpp"

namespace rheomap {
namespace {

// Two sets of cycles and whether their means differ by more than 3 standard errors of the difference.
struct Comparison {
  MeanSpread a, b;
  double diff = 0, three_se = 0;
  bool differ() const { return diff > three_se; }
};
Comparison compare(const std::vector<double>& a, const std::vector<double>& b) {
  Comparison c{mean_spread(a), mean_spread(b)};
  c.diff = std::fabs(c.a.mean - c.b.mean);
  c.three_se = 3 * std::sqrt(c.a.spread * c.a.spread / c.a.cycles + c.b.spread * c.b.spread / c.b.cycles);
  return c;
}

double wrap(double a) {
  while (a > std::numbers::pi) a -= 2 * std::numbers::pi;
  while (a <= -std::numbers::pi) a += 2 * std::numbers::pi;
  return a;
}
// The cycles' records as the run booked them (wall work, and the floor's force that tells a flight).
std::vector<CycleRecord> cycle_records(const RunReader& run) {
  const auto work = run.cycles("wall_work_J");
  std::vector<double> floor;  // none in a run.h5 from before 2026-12-17: no bed counts as resting
  try {
    floor = run.cycles("min_floor_force_over_weight");
  } catch (const h5::Error&) {
  }
  std::vector<CycleRecord> c(work.size());
  for (std::size_t k = 0; k < c.size(); ++k) {
    c[k].index = static_cast<int>(k);
    c[k].wall_work_J = work[k];
    c[k].min_floor_force_over_weight = k < floor.size() ? floor[k] : 0.0;
  }
  return c;
}

}  // namespace

MeanSpread mean_spread(const std::vector<double>& v) {
  MeanSpread m;
  m.cycles = static_cast<int>(v.size());
  if (v.empty()) return m;
  for (double x : v) m.mean += x / v.size();
  for (double x : v) m.spread += (x - m.mean) * (x - m.mean);
  m.spread = v.size() > 1 ? std::sqrt(m.spread / (v.size() - 1)) : 0.0;
  return m;
}

void first_harmonic(const std::vector<double>& t, const std::vector<double>& f, double omega, double& c0, double& R,
                    double& theta) {
  Eigen::MatrixXd A(t.size(), 3);
  Eigen::VectorXd y(t.size());
  for (std::size_t k = 0; k < t.size(); ++k) {
    A(k, 0) = 1;
    A(k, 1) = std::cos(omega * t[k]);
    A(k, 2) = std::sin(omega * t[k]);
    y(k) = f[k];
  }
  const Eigen::Vector3d c = A.colPivHouseholderQr().solve(y);
  c0 = c(0);
  R = std::hypot(c(1), c(2));
  theta = std::atan2(c(1), c(2));  // a cos + b sin = R sin(wt + theta), tan theta = a / b
}

DampingMeasures damping_measures(const RunReader& run, int judged_cycles) {
  DampingMeasures d;
  const Scene& s = run.scene();
  const auto work = run.cycles("wall_work_J");
  const auto index = run.cycles("index");
  std::vector<double> channels(work.size(), 0.0);
  for (const char* ch : {"normal_damping_J", "tangential_damping_J", "sliding_J", "rolling_J"}) {
    const auto c = run.cycles(ch);
    for (std::size_t k = 0; k < c.size(); ++k) channels[k] += c[k];
  }
  // The recorded cycles; a whole number of 4 of them when there are at least 4, because
  // period-doubled bouncing beds alternate hard and soft impacts (shared/notes/peer-baselines.md).
  const int total = static_cast<int>(work.size());
  int used = std::min(run.recorded_cycles(), total);
  if (used >= 4) used -= used % 4;
  d.first_cycle = total - used;
  d.last_cycle = total - 1;
  std::vector<double> w(work.end() - used, work.end()), c(channels.end() - used, channels.end());
  d.dissipated_per_cycle_J = mean_spread(w);
  d.channels_per_cycle_J = mean_spread(c);
  const double W = d.dissipated_per_cycle_J.mean * used, C = d.channels_per_cycle_J.mean * used;
  d.channels_vs_work = std::fabs(W) > 0 ? std::fabs(C - W) / std::fabs(W) : 0.0;

  const double omega = drive::omega_rad_s(s.drive.frequency_hz), A = s.drive.driven() ? s.drive.amplitude_m : 0.0;
  d.reference_energy_J = drive::reference_energy_J(run.total_mass_kg(), A, s.drive.frequency_hz);
  // A converged stop is judged on the cycles it stopped on: the recorded ones after it would
  // otherwise move the cut, the batch length or the trend test that the stop already passed.
  d.judged_cycles = judged_cycles > 0 && judged_cycles < total ? judged_cycles : total;
  d.series = cycle_series({work.begin(), work.begin() + d.judged_cycles}, d.reference_energy_J);
  // Resting over the 8 cycles before the recorded ones (where run control stopped it) or the last 8.
  const std::vector<CycleRecord> books = cycle_records(run);
  const std::vector<CycleRecord> before_recording(books.begin(),
                                                  books.end() - std::min<long>(run.recorded_cycles(), books.size()));
  const bool rested = resting_bed(books, d.reference_energy_J, s.run_control.psi_floor) ||
                      resting_bed(before_recording, d.reference_energy_J, s.run_control.psi_floor);
  d.psi_floor = s.run_control.psi_floor;
  if (d.reference_energy_J > 0) {
    // psi over the stationary window, where it has an interval; else over the recorded cycles.
    const bool windowed = d.series.psi && d.series.psi_half_width;
    const double work_J = windowed ? d.series.wall_work_J.mean : d.dissipated_per_cycle_J.mean;
    d.psi = work_J / d.reference_energy_J;
    d.psi_half_width = d.series.psi_half_width;
    d.resting = rested && *d.psi < d.psi_floor;
    if (d.judged_cycles < total && windowed) {
      // The recorded cycles after a converged stop check it: outside psi's interval by more than
      // their own 3 standard errors (cycles taken as independent), the bed changed after the stop.
      d.recorded_psi = d.dissipated_per_cycle_J.mean / d.reference_energy_J;
      const double three_se = 3 * d.dissipated_per_cycle_J.spread / std::sqrt(static_cast<double>(used)) / d.reference_energy_J;
      d.drift_after_stop = std::fabs(*d.recorded_psi - *d.psi) > *d.psi_half_width + three_se;
    }
    d.loss_factor = *d.psi / (2 * std::numbers::pi);
    d.equivalent_viscous_damping_N_s_m = work_J / (std::numbers::pi * omega * A * A);
  }
  if (!d.series.psi_half_width && d.reference_energy_J > 0)
    d.warnings.push_back("psi has no interval: fewer than 4 batches of whole periods after the warm-up cut (cycle " +
                         std::to_string(d.series.stationary_from_cycle) + "); simulate more cycles");
  if (d.drift_after_stop) {
    const double change = std::fabs(*d.recorded_psi - *d.psi), tolerance = psi_tolerance(s.run_control, *d.psi);
    char buf[320];
    std::snprintf(buf, sizeof buf,
                  "the recorded cycles give psi %.4g, outside the interval of the converged psi: the bed still changes "
                  "(by %.3g, %s the tolerance %.3g; raise run_control.min_stationary_cycles for a longer window)",
                  *d.recorded_psi, change, change > tolerance ? "beyond" : "within", tolerance);
    d.warnings.push_back(buf);
  }
  if (d.first_cycle < d.series.stationary_from_cycle)
    d.warnings.push_back("the recorded cycles begin at cycle " + std::to_string(d.first_cycle) +
                         ", before the stationary window (cycle " + std::to_string(d.series.stationary_from_cycle) +
                         "): fields and phase label include the warm-up (run_control.mode = \"adaptive\" records "
                         "inside it)");

  // Steady state: the two halves of the cycles used dissipate alike.
  if (used >= 4) {
    const int h = used / 2;
    const Comparison c = compare({w.begin(), w.begin() + h}, {w.begin() + h, w.end()});
    d.steady = !c.differ() || c.diff <= 0.05 * std::fabs(d.dissipated_per_cycle_J.mean) ||
               std::fabs(d.dissipated_per_cycle_J.mean) < 1e-12;
    char buf[256];
    std::snprintf(buf, sizeof buf,
                  "wall work per cycle, first vs second half of cycles %d-%d: %.4g vs %.4g J (difference %.3g J; "
                  "3 standard errors %.3g J, 5 %% of the mean %.3g J)",
                  d.first_cycle, d.last_cycle, c.a.mean, c.b.mean, c.diff, c.three_se,
                  0.05 * std::fabs(d.dissipated_per_cycle_J.mean));
    d.steady_test = buf;
    // Period doubling: alternate cycles take different work (a bed that lands every second cycle).
    std::vector<double> even, odd;
    for (int k = 0; k < used; ++k) (k % 2 ? odd : even).push_back(w[k]);
    const Comparison p = compare(even, odd);
    d.period_two = p.differ();
    std::snprintf(buf, sizeof buf,
                  "wall work per cycle, alternate cycles of %d-%d: %.4g vs %.4g J (difference %.3g J; 3 standard errors %.3g J)",
                  d.first_cycle, d.last_cycle, p.a.mean, p.b.mean, p.diff, p.three_se);
    d.period_two_test = buf;
  } else {
    d.steady_test = "fewer than 4 recorded cycles: steady state not tested";
    d.period_two_test = "fewer than 4 recorded cycles: period doubling not tested";
  }
  if (!d.steady) d.warnings.push_back("steady state not reached: " + d.steady_test + "; simulate more cycles");
  if (d.channels_vs_work > 0.01 && std::fabs(W) > 1e-12)
    d.warnings.push_back("dissipation channels and wall work differ by " + std::to_string(100 * d.channels_vs_work) +
                         " % over the cycles used (energy still being stored or released)");

  // Apparent mass and phase lag, one fit per cycle of the impulse-averaged total wall force (z).
  if (A > 0) {
    const auto t = run.energy("time_s");
    const auto imp = run.energy("wall_impulse_Ns");  // samples x 6 x 3, cumulative
    std::vector<double> tm, fz;
    for (std::size_t k = 1; k < t.size(); ++k) {
      double dz = 0;
      for (int wall = 0; wall < 6; ++wall) dz += imp[(k * 6 + wall) * 3 + 2] - imp[((k - 1) * 6 + wall) * 3 + 2];
      tm.push_back(0.5 * (t[k] + t[k - 1]));
      fz.push_back(dz / (t[k] - t[k - 1]));
    }
    std::vector<double> masses, lags;
    const double period = 1.0 / s.drive.frequency_hz;
    for (int cyc = d.first_cycle; cyc <= d.last_cycle; ++cyc) {
      const double t0 = run.drive_start_s() + cyc * period, t1 = t0 + period;
      std::vector<double> ct, cf;
      for (std::size_t k = 0; k < tm.size(); ++k)
        if (tm[k] >= t0 && tm[k] < t1) ct.push_back(tm[k]), cf.push_back(fz[k]);
      if (ct.size() < 8) continue;
      double c0, R, theta;
      first_harmonic(ct, cf, omega, c0, R, theta);
      // A bed that moves with the box feels M (a + g), a = -A w^2 sin wt = A w^2 sin(wt + pi):
      // apparent mass R / (A w^2), phase lag pi - theta (positive: the force lags, energy is taken).
      masses.push_back(R / (A * omega * omega));
      lags.push_back(wrap(std::numbers::pi - theta));
    }
    d.apparent_mass_kg = mean_spread(masses);
    d.phase_lag_rad = mean_spread(lags);
  }
  (void)index;
  return d;
}

std::string psi_text(const DampingMeasures& d) {
  char b[96];
  if (!d.psi) return "undefined";
  if (d.resting) {
    std::snprintf(b, sizeof b, "< %g", d.psi_floor);
    return b;
  }
  if (!d.psi_half_width || !(*d.psi_half_width > 0)) {
    std::snprintf(b, sizeof b, "%.3g", *d.psi);
    return b;
  }
  // Two significant digits of the half-width, the value to the same decimal.
  const int decimals = std::clamp(1 - static_cast<int>(std::floor(std::log10(*d.psi_half_width))), 0, 12);
  std::snprintf(b, sizeof b, "%.*f +- %.*f", decimals, *d.psi, decimals, *d.psi_half_width);
  return b;
}

}  // namespace rheomap
