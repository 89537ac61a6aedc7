#pragma once
// The drive's derived quantities, computed here only: z_box(t) = A sin(omega t), omega = 2 pi f,
// Gamma = A omega^2 / g (peak acceleration in g), S = A^2 omega^2 / (g d) (shaking strength).
#include <cmath>
#include <numbers>

namespace rheomap::drive {

inline double omega_rad_s(double frequency_hz) { return 2 * std::numbers::pi * frequency_hz; }

// 0 without gravity.
inline double gamma(double amplitude_m, double frequency_hz, double g_m_s2) {
  const double omega = omega_rad_s(frequency_hz);
  return g_m_s2 > 0 ? amplitude_m * omega * omega / g_m_s2 : 0.0;
}
inline double shaking_strength(double amplitude_m, double frequency_hz, double g_m_s2, double diameter_m) {
  const double omega = omega_rad_s(frequency_hz);
  return g_m_s2 > 0 ? std::pow(amplitude_m * omega, 2) / (g_m_s2 * diameter_m) : 0.0;
}

// E_ref = 1/2 M (A omega)^2, the energy psi = (wall work per cycle) / E_ref is measured against.
inline double reference_energy_J(double mass_kg, double amplitude_m, double frequency_hz) {
  const double v = amplitude_m * omega_rad_s(frequency_hz);
  return 0.5 * mass_kg * v * v;
}

// The box's peak speed A omega: the pictures' unit of speed relative to the box.
inline double peak_box_speed_m_s(double amplitude_m, double frequency_hz) { return amplitude_m * omega_rad_s(frequency_hz); }

// Twice the box's peak speed, 2 A omega: the fastest a sphere meets a wall moving against it.
// (Written as 4 A pi f, the order the time step has always been computed in.)
inline double twice_peak_box_speed_m_s(double amplitude_m, double frequency_hz) {
  return 2 * amplitude_m * 2 * std::numbers::pi * frequency_hz;
}

// The amplitudes that give a Gamma or an S at frequency f (the sweep's dimensionless axes).
inline double amplitude_for_gamma(double gamma, double frequency_hz, double g_m_s2) {
  const double omega = omega_rad_s(frequency_hz);
  return gamma * g_m_s2 / (omega * omega);
}
inline double amplitude_for_shaking_strength(double s, double frequency_hz, double g_m_s2, double diameter_m) {
  return std::sqrt(s * g_m_s2 * diameter_m) / omega_rad_s(frequency_hz);
}

// The drive at a given A (or Gamma and S together): omega from Gamma or S, A from both.
inline double omega_for_gamma(double gamma, double amplitude_m, double g_m_s2) { return std::sqrt(gamma * g_m_s2 / amplitude_m); }
inline double omega_for_shaking_strength(double s, double amplitude_m, double g_m_s2, double diameter_m) {
  return std::sqrt(s * g_m_s2 * diameter_m) / amplitude_m;
}
inline double amplitude_for_gamma_and_shaking_strength(double gamma, double s, double diameter_m) {
  return diameter_m * s / gamma;  // S / Gamma = A / d
}
inline double frequency_hz(double omega_rad_s) { return omega_rad_s / (2 * std::numbers::pi); }

// The g at which a run saw Gamma at (A, f): what a map of runs draws its Gamma lines with.
inline double gravity_of(double gamma, double amplitude_m, double frequency_hz) {
  const double omega = omega_rad_s(frequency_hz);
  return amplitude_m * omega * omega / gamma;
}

}  // namespace rheomap::drive
