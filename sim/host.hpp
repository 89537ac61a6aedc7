#pragma once
// The box carried by a host structure: a mass M (the box and what it is fixed to, beyond the
// particles) on a spring k and a dashpot c to ground, driven by a harmonic force F0 sin(omega t) on
// the mass or a harmonic base motion y(t) = Y sin(omega t):
//   M z'' = -k (z - y) - c (z' - y') + F(t) + F_p,
// F_p the particles' force on the walls, fed back every step through the same contact code. z is
// measured from where the spring holds the empty host's weight, so gravity acts on the host only
// through the particles. The empty host's response, exact, is computed here too: the reference
// every run with particles is read against.
#include <cmath>
#include <string>

#include "sim/drive.hpp"

namespace rheomap {

// The [host] section of a scene (mass 0: no host, the box follows the prescribed drive).
struct HostSpec {
  double mass_kg = 0;
  double natural_frequency_hz = 0;  // of the empty host, sqrt(k / M) / (2 pi)
  double damping_ratio = 0.02;      // of the empty host, c / (2 sqrt(k M))
  std::string excitation = "force";  // or "base"
  double force_amplitude_N = 0;
  double base_amplitude_m = 0;

  bool present() const { return mass_kg > 0; }
  bool base() const { return excitation == "base"; }
  double stiffness_N_m() const { return mass_kg * std::pow(drive::omega_rad_s(natural_frequency_hz), 2); }
  double damping_N_s_m() const { return 2 * damping_ratio * std::sqrt(stiffness_N_m() * mass_kg); }
};

// The steady response z = amplitude sin(omega t - phase) of a mass M on the host's spring and
// dashpot (M = host.mass_kg: the empty host; + the particles' mass: the bed as a rigid added mass).
struct HostResponse {
  double amplitude_m = 0;
  double phase_rad = 0;  // lag behind the excitation, in [0, pi] for a force
};
HostResponse steady_response(const HostSpec& h, double mass_kg, double frequency_hz);
// The largest steady amplitude of that mass on the host over all frequencies (at its resonance):
// the peak a damper is judged against.
double peak_steady_amplitude_m(const HostSpec& h, double mass_kg);

// The host's state, stepped like the particles: kick() after the forces at t (v from t - dt/2 to
// t + dt/2, centred dashpot: second order and stable for any damping), drift() to t + dt.
struct HostMotion {
  double z_m = 0;           // at t
  double z_before_m = 0;    // at t - dt
  double v_half_m_s = 0;    // at t - dt/2 before the kick, t + dt/2 after it
  double v_wall_m_s = 0;    // at t, predicted from the last acceleration: what the walls move with in the forces
  double v_synced_m_s = 0;  // at t, once kicked: the mean of the two half steps (the records' and the books')
  double a_m_s2 = 0;        // of the last kick
  // The host's own books since the drive started (J): what the excitation put in, what its
  // dashpot took, and the work of the particles' force on the walls, on the host.
  double drive_work_J = 0, damping_J = 0, particle_work_J = 0;

  // The excitation at t: the force F(t) on the mass, or the base's y(t) and y'(t).
  struct Excitation {
    double force_N = 0, base_m = 0, base_m_s = 0;
  };
  static Excitation at(const HostSpec& h, double omega_rad_s, double t_s);
  void kick(const HostSpec& h, double omega_rad_s, double t_s, double dt_s, double particle_force_N);
  void drift(double dt_s);
  // Kinetic plus spring energy at t, between kick() and drift().
  double stored_J(const HostSpec& h, double omega_rad_s, double t_s) const;
};

}  // namespace rheomap
