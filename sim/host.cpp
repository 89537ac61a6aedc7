#include "sim/host.hpp"

#include <complex>
#include <numbers>

namespace rheomap {

HostResponse steady_response(const HostSpec& h, double mass_kg, double frequency_hz) {
  const double w = drive::omega_rad_s(frequency_hz), k = h.stiffness_N_m(), c = h.damping_N_s_m();
  const std::complex<double> dynamic{k - mass_kg * w * w, c * w};  // (k - M w^2) + i c w
  // z / excitation: 1 / dynamic for a force; (k + i c w) / dynamic for a base motion.
  const std::complex<double> ratio = h.base() ? std::complex<double>{k, c * w} / dynamic : 1.0 / dynamic;
  const double amplitude_in = h.base() ? h.base_amplitude_m : h.force_amplitude_N;
  return {amplitude_in * std::abs(ratio), -std::arg(ratio)};
}

double peak_steady_amplitude_m(const HostSpec& h, double mass_kg) {
  // One maximum: for a force at f0 sqrt(1 - 2 zeta^2), towards 0 as zeta nears 1 / sqrt 2 (beyond,
  // the static F0 / k as f -> 0); for a base motion within (f0 / sqrt 2, f0]. Golden-section search
  // from f0 / 1000 (F0 / k to 1e-6) to 3 f0.
  const double f0 = std::sqrt(h.stiffness_N_m() / mass_kg) / (2 * std::numbers::pi);
  const double r = (std::sqrt(5.0) - 1) / 2;
  double a = f0 / 1000, b = 3 * f0, c = b - r * (b - a), d = a + r * (b - a);
  auto x = [&](double f) { return steady_response(h, mass_kg, f).amplitude_m; };
  for (int k = 0; k < 100 && b - a > 1e-12 * f0; ++k) {
    if (x(c) > x(d)) b = d;
    else a = c;
    c = b - r * (b - a), d = a + r * (b - a);
  }
  return x(0.5 * (a + b));
}

HostMotion::Excitation HostMotion::at(const HostSpec& h, double omega_rad_s, double t_s) {
  const double s = std::sin(omega_rad_s * t_s), c = std::cos(omega_rad_s * t_s);
  if (h.base()) return {0, h.base_amplitude_m * s, h.base_amplitude_m * omega_rad_s * c};
  return {h.force_amplitude_N * s, 0, 0};
}

void HostMotion::kick(const HostSpec& h, double omega_rad_s, double t_s, double dt_s, double particle_force_N) {
  const double M = h.mass_kg, k = h.stiffness_N_m(), c = h.damping_N_s_m();
  const Excitation e = at(h, omega_rad_s, t_s);
  // M (v+ - v-) / dt = -k (z - y) - c ((v+ + v-) / 2 - y') + F + F_p, solved for v+.
  const double g = 0.5 * c * dt_s / M;
  const double push_N = -k * (z_m - e.base_m) + c * e.base_m_s + e.force_N + particle_force_N;
  const double v_next = (v_half_m_s * (1 - g) + dt_s * push_N / M) / (1 + g);
  v_synced_m_s = 0.5 * (v_half_m_s + v_next);
  a_m_s2 = (v_next - v_half_m_s) / dt_s;
  v_half_m_s = v_next;
  // dE/dt = F v + (what the base does on spring and dashpot) - c (v - y')^2 + F_p v.
  const double slip = v_synced_m_s - e.base_m_s;
  drive_work_J += (e.force_N * v_synced_m_s - (k * (z_m - e.base_m) + c * slip) * e.base_m_s) * dt_s;
  damping_J += c * slip * slip * dt_s;
  particle_work_J += particle_force_N * v_synced_m_s * dt_s;
}

void HostMotion::drift(double dt_s) {
  z_before_m = z_m;
  z_m += v_half_m_s * dt_s;
  v_wall_m_s = v_half_m_s + 0.5 * a_m_s2 * dt_s;
}

double HostMotion::stored_J(const HostSpec& h, double omega_rad_s, double t_s) const {
  const double stretch = z_m - at(h, omega_rad_s, t_s).base_m;
  return 0.5 * h.mass_kg * v_synced_m_s * v_synced_m_s + 0.5 * h.stiffness_N_m() * stretch * stretch;
}

}  // namespace rheomap
