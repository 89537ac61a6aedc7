#include "maps/analysis/host_response.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <numbers>

#include <nlohmann/json.hpp>

#include "sim/cycle_statistics.hpp"
#include "sim/harmonic_fit.hpp"

namespace rheomap {
MeasuredResponse measured_response(double frequency_hz, const SteadyResponse& s) {
  MeasuredResponse m;
  m.frequency_hz = frequency_hz;
  m.cycles = s.fitted_cycles, m.warm_up_cycles = static_cast<int>(s.cut.start), m.stationary = s.stationary();
  m.amplitude_m = s.amplitude_m.mean, m.amplitude_half_width_m = s.amplitude_m.half_width;
  m.lag_rad = s.lag_rad.mean, m.lag_half_width_rad = s.lag_rad.half_width;
  return m;
}

MeasuredResponse measure_host_response(const RunReader& run, int judged_cycles) {
  auto x = run.cycles("host_amplitude_m"), lag = run.cycles("host_lag_rad");
  if (judged_cycles > 0) {
    x.resize(std::min(x.size(), static_cast<std::size_t>(judged_cycles)));
    lag.resize(std::min(lag.size(), static_cast<std::size_t>(judged_cycles)));
  }
  return measured_response(run.scene().drive.frequency_hz, steady_response_of(x, lag));
}

namespace {
// The largest of the sampled amplitudes, refined by the vertex of the parabola through it and its
// neighbours in (f^2, 1 / X^2) where that lies between them: a linear oscillator driven by a force
// has 1 / X^2 = ((k - M w^2)^2 + (c w)^2) / F^2, a parabola in w^2, so its peak is read exactly
// from any three samples around it (a bed's response is read against that model).
struct Peak {
  std::size_t top = 0;
  double frequency_hz = 0, amplitude_m = 0;
};
Peak peak_of(const std::vector<double>& f, const std::vector<double>& x) {
  Peak pk;
  for (std::size_t i = 1; i < x.size(); ++i)
    if (x[i] > x[pk.top]) pk.top = i;
  const std::size_t top = pk.top;
  pk.frequency_hz = f[top], pk.amplitude_m = x[top];
  if (top > 0 && top + 1 < x.size() && x[top - 1] > 0 && x[top + 1] > 0) {
    const double x0 = f[top - 1] * f[top - 1], x1 = f[top] * f[top], x2 = f[top + 1] * f[top + 1];
    const double y0 = 1 / (x[top - 1] * x[top - 1]), y1 = 1 / (x[top] * x[top]), y2 = 1 / (x[top + 1] * x[top + 1]);
    const double d = (x0 - x1) * (x0 - x2) * (x1 - x2);
    const double A = (x2 * (y1 - y0) + x1 * (y0 - y2) + x0 * (y2 - y1)) / d;
    const double B = (x2 * x2 * (y0 - y1) + x1 * x1 * (y2 - y0) + x0 * x0 * (y1 - y2)) / d;
    const double C = (x1 * x2 * (x1 - x2) * y0 + x2 * x0 * (x2 - x0) * y1 + x0 * x1 * (x0 - x1) * y2) / d;
    const double xv = -B / (2 * A), least = C - B * B / (4 * A);
    if (A > 0 && xv > x0 && xv < x2 && least > 0) pk.frequency_hz = std::sqrt(xv), pk.amplitude_m = 1 / std::sqrt(least);
  }
  return pk;
}
}  // namespace

FrequencyResponse frequency_response(const HostSpec& h, double particle_mass_kg, std::vector<MeasuredResponse> points) {
  FrequencyResponse r;
  r.host = h, r.particle_mass_kg = particle_mass_kg;
  std::sort(points.begin(), points.end(), [](const auto& a, const auto& b) { return a.frequency_hz < b.frequency_hz; });
  r.points = std::move(points);
  const double k = h.stiffness_N_m();
  r.empty_hz = std::sqrt(k / h.mass_kg) / (2 * std::numbers::pi);
  r.rigid_hz = std::sqrt(k / (h.mass_kg + particle_mass_kg)) / (2 * std::numbers::pi);
  r.empty_peak_m = peak_steady_amplitude_m(h, h.mass_kg);
  const auto& p = r.points;
  if (p.empty()) return r;
  std::vector<double> f, x;
  for (const auto& q : p) f.push_back(q.frequency_hz), x.push_back(q.amplitude_m);
  const Peak peak = peak_of(f, x);
  const std::size_t top = peak.top;
  r.peak_hz = peak.frequency_hz, r.peak_amplitude_m = peak.amplitude_m, r.peak_half_width_m = p[top].amplitude_half_width_m;
  r.rigid_peak_m = peak_steady_amplitude_m(h, h.mass_kg + particle_mass_kg);
  // The SDOF's peak amplification Q = 1 / (2 zeta sqrt(1 - zeta^2)), solved for zeta (a base
  // excitation's transmissibility peaks at the same Q to first order in zeta).
  r.amplification = r.peak_amplitude_m / (h.base() ? h.base_amplitude_m : h.force_amplitude_N / k);
  const double Q = r.amplification;
  r.zeta_from_peak = Q > 1 ? std::sqrt(0.5 * (1 - std::sqrt(1 - 1 / (Q * Q)))) : 1 / std::sqrt(2.0);
  // Half power: where the amplitude crosses peak / sqrt 2 on each side, linearly between points.
  const double half = r.peak_amplitude_m / std::sqrt(2.0);
  std::optional<double> f1, f2;
  for (std::size_t i = top; i > 0; --i)
    if (p[i - 1].amplitude_m < half) {
      f1 = p[i - 1].frequency_hz +
           (half - p[i - 1].amplitude_m) / (p[i].amplitude_m - p[i - 1].amplitude_m) * (p[i].frequency_hz - p[i - 1].frequency_hz);
      break;
    }
  for (std::size_t i = top; i + 1 < p.size(); ++i)
    if (p[i + 1].amplitude_m < half) {
      f2 = p[i].frequency_hz +
           (p[i].amplitude_m - half) / (p[i].amplitude_m - p[i + 1].amplitude_m) * (p[i + 1].frequency_hz - p[i].frequency_hz);
      break;
    }
  if (f1 && f2) r.zeta_half_power = (*f2 - *f1) / (2 * r.peak_hz);
  return r;
}

void FrequencyResponse::write_csv(const std::string& path) const {
  std::ofstream out(path);
  out << "frequency_hz,amplitude_m,amplitude_half_width_m,lag_rad,lag_half_width_rad,cycles,warm_up_cycles,stationary,"
         "empty_host_amplitude_m,empty_host_lag_rad,rigid_added_mass_amplitude_m,rigid_added_mass_lag_rad\n";
  out.precision(9);
  for (const auto& q : points) {
    const HostResponse e = steady_response(host, host.mass_kg, q.frequency_hz);
    const HostResponse g = steady_response(host, host.mass_kg + particle_mass_kg, q.frequency_hz);
    out << q.frequency_hz << ',' << q.amplitude_m << ',' << q.amplitude_half_width_m << ',' << q.lag_rad << ','
        << q.lag_half_width_rad << ',' << q.cycles << ',' << q.warm_up_cycles << ',' << (q.stationary ? "yes" : "no") << ','
        << e.amplitude_m << ',' << e.phase_rad << ',' << g.amplitude_m << ',' << g.phase_rad << '\n';
  }
}

void FrequencyResponse::write_json(const std::string& path) const {
  nlohmann::json j;
  j["host"] = {{"mass_kg", host.mass_kg},
               {"natural_frequency_hz", host.natural_frequency_hz},
               {"damping_ratio", host.damping_ratio},
               {"excitation", host.excitation},
               {"force_amplitude_N", host.force_amplitude_N},
               {"base_amplitude_m", host.base_amplitude_m}};
  j["particle_mass_kg"] = particle_mass_kg;
  j["peak"] = {{"frequency_hz", peak_hz}, {"amplitude_m", peak_amplitude_m}, {"amplification", amplification}};
  j["effective_damping_ratio"] = {{"from_peak", zeta_from_peak},
                                  {"from_half_power", zeta_half_power ? nlohmann::json(*zeta_half_power) : nlohmann::json()}};
  j["resonance_hz"] = {{"measured", peak_hz}, {"empty_host", empty_hz}, {"rigid_added_mass", rigid_hz}};
  j["peak_reduction"] = {{"against_empty_host", reduction_vs_empty()}, {"against_rigid_added_mass", reduction_vs_rigid()}};
  j["reference_peak_amplitude_m"] = {{"empty_host_exact", empty_peak_m}, {"rigid_added_mass_exact", rigid_peak_m}};
  std::ofstream(path) << j.dump(2) << '\n';
}

std::vector<int> ranked_by_reduction(const std::vector<DesignResponse>& designs) {
  std::vector<int> order(designs.size());
  for (std::size_t k = 0; k < order.size(); ++k) order[k] = static_cast<int>(k);
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) {
    const auto& x = designs[a].response;
    const auto& y = designs[b].response;
    if (x.points.empty() != y.points.empty()) return y.points.empty();
    return x.reduction_vs_rigid() > y.reduction_vs_rigid();
  });
  return order;
}

void write_design_ranking(const std::string& path, const std::vector<DesignResponse>& designs, const std::vector<int>& order) {
  std::ofstream out(path);
  out << "rank,design,files,peak_hz,peak_amplitude_m,peak_half_width_m,rigid_added_mass_peak_m,reduction_vs_rigid,"
         "reduction_half_width,reduction_vs_empty,zeta_from_peak,zeta_half_power,particle_mass_kg,rigid_added_mass_hz\n";
  out.precision(9);
  int rank = 0;
  for (int d : order) {
    const FrequencyResponse& r = designs[d].response;
    char files[16];
    std::snprintf(files, sizeof files, "frf_d%02d", d);
    out << ++rank << ",\"" << designs[d].name << "\"," << files << ',';
    if (r.points.empty()) {  // no frequency ran to the end: nothing measured, not even the bed's mass
      out << ",,,,,,,,,,\n";
      continue;
    }
    out << r.peak_hz << ',' << r.peak_amplitude_m << ',' << r.peak_half_width_m << ',' << r.rigid_peak_m << ','
        << r.reduction_vs_rigid() << ',' << (r.peak_half_width_m >= 0 ? r.peak_half_width_m / r.rigid_peak_m : -1.0) << ','
        << r.reduction_vs_empty() << ',' << r.zeta_from_peak << ',';
    if (r.zeta_half_power) out << *r.zeta_half_power;
    out << ',' << r.particle_mass_kg << ',' << r.rigid_hz << '\n';
  }
}

}  // namespace rheomap
