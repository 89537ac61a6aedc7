// The box on a host structure (a mass on a spring and dashpot), in its exact limits: with no
// particles it is the textbook single-degree-of-freedom oscillator, amplitude and phase across the
// resonance; a bed that never leaves the floor is a rigid added mass, the resonance moving to
// sqrt(k / (M + m)); the host's own books close with its channels (drive, dashpot, the particles'
// work on it); and a host section that contradicts itself or the prescribed drive names the key.
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <numbers>
#include <string>

#include <gtest/gtest.h>

#include "sim/harmonic_fit.hpp"
#include "sim/host.hpp"
#include "sim/run.hpp"
#include "sim/run_file.hpp"
#include "sim/run_reader.hpp"
#include "tests/sim/test_support.hpp"

namespace fs = std::filesystem;
using namespace rheomap;

namespace {

constexpr double kPi = std::numbers::pi;

// z(t) = a sin(w t) + b cos(w t) + offset, least squares over the last `cycles` whole cycles of the
// run's box series: the steady amplitude and its lag behind sin(w t).
struct Fit {
  double amplitude_m, phase_rad, offset_m;
};
Fit fit_last_cycles(const std::string& run_dir, double frequency_hz, int cycles) {
  const RunReader run(run_file_path(run_dir).string());
  const auto t = run.energy("time_s"), z = run.energy("container_z_m");
  const double w = 2 * kPi * frequency_hz, from = t.back() - cycles / frequency_hz;
  double S[3][3] = {}, r[3] = {};
  for (std::size_t k = 0; k < t.size(); ++k) {
    if (t[k] < from) continue;
    const double f[3] = {std::sin(w * t[k]), std::cos(w * t[k]), 1};
    for (int i = 0; i < 3; ++i) {
      r[i] += f[i] * z[k];
      for (int j = 0; j < 3; ++j) S[i][j] += f[i] * f[j];
    }
  }
  // Cramer's rule on the 3 x 3 normal equations.
  auto det = [](double m[3][3]) {
    return m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1]) - m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0]) +
           m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0]);
  };
  double x[3];
  for (int c = 0; c < 3; ++c) {
    double m[3][3];
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) m[i][j] = j == c ? r[i] : S[i][j];
    x[c] = det(m) / det(S);
  }
  return {std::hypot(x[0], x[1]), std::atan2(-x[1], x[0]), x[2]};
}

std::string host_scene(const std::string& particles, const std::string& host, double frequency_hz, int cycles) {
  return "[container]\nsize_m = [0.02, 0.006, 0.02]\n[drive]\nfrequency_hz = " + std::to_string(frequency_hz) +
         "\ncycles = " + std::to_string(cycles) + "\nrecord_cycles = 0\n[particles]\n" + particles + "\n[host]\n" + host +
         "\n[output]\nenergy_samples_per_cycle = 64\n"
         // The textbook limits fit the last cycles of a run whose ringing has died: every cycle run.
         "[run_control]\nmode = \"fixed\"\n";
}

struct Dir {
  fs::path path = fs::temp_directory_path() / ("rheomap_host_" + std::to_string(::getpid()));
  Dir() { fs::remove_all(path); }
  ~Dir() { fs::remove_all(path); }
};

RunResult run_in(const Scene& s, const fs::path& out, const fs::path& cache) {
  RunOptions opt;
  opt.out_dir = out.string();
  opt.fill.cache_dir = cache.string();
  opt.checkpoint_every_s = 0;
  return run_scene(s, opt);
}

TEST(Host, AnEmptyBoxIsTheTextbookOscillatorAcrossItsResonance) {
  const Dir dir;
  // M = 1 kg, f_n = 40 Hz, zeta = 0.05, F0 = 1 N: k = M (2 pi 40)^2, c = 2 zeta sqrt(k M).
  const double M = 1, fn = 40, zeta = 0.05, F0 = 1;
  const double k = M * std::pow(2 * kPi * fn, 2), c = 2 * zeta * std::sqrt(k * M);
  for (const double ratio : {0.5, 0.9, 1.0, 1.1, 2.0}) {
    const double f = ratio * fn, w = 2 * kPi * f;
    // Ringing decays as exp(-zeta w_n t): 12 / (zeta w_n) = 0.95 s before the fit's last 8 cycles.
    const int cycles = static_cast<int>(std::ceil(0.95 * f)) + 8;
    const Scene s = test::scene_from(host_scene("count = 0", "mass_kg = 1\nnatural_frequency_hz = 40\ndamping_ratio = 0.05\n"
                                                             "force_amplitude_N = 1",
                                                f, cycles));
    const fs::path out = dir.path / ("r" + std::to_string(ratio));
    const RunResult r = run_in(s, out, dir.path / "cache");
    ASSERT_EQ(r.status, "ok") << r.error;
    const Fit fit = fit_last_cycles(out.string(), f, 8);
    // The textbook response, written out: X = F0 / sqrt((k - M w^2)^2 + (c w)^2), lag atan2(c w, k - M w^2).
    const double X = F0 / std::hypot(k - M * w * w, c * w), lag = std::atan2(c * w, k - M * w * w);
    EXPECT_NEAR(fit.amplitude_m, X, 0.01 * X) << "f / f_n = " << ratio;
    EXPECT_NEAR(fit.phase_rad, lag, 0.01 * std::max(lag, 0.1)) << "f / f_n = " << ratio;
    EXPECT_NEAR(steady_response(s.host, M, f).amplitude_m, X, 1e-12 * X);
    EXPECT_NEAR(steady_response(s.host, M, f).phase_rad, lag, 1e-12);
    // The host's books: what the force put in went to its dashpot and its stored energy.
    EXPECT_LT(r.host_balance_residual, 1e-3) << "f / f_n = " << ratio;
    EXPECT_GT(r.host_end.drive_work_J, 0);
    EXPECT_EQ(r.host_end.particle_work_J, 0);
  }
}

TEST(Host, ABaseMotionTransmitsAsTheTextbookSays) {
  const Dir dir;
  const double fn = 40, zeta = 0.05, Y = 1e-4;
  const double f = 1.2 * fn, r = f / fn;
  const Scene s = test::scene_from(host_scene("count = 0", "mass_kg = 0.5\nnatural_frequency_hz = 40\ndamping_ratio = 0.05\n"
                                                           "excitation = \"base\"\nbase_amplitude_m = 1e-4",
                                              f, 60));
  const RunResult run = run_in(s, dir.path / "base", dir.path / "cache");
  ASSERT_EQ(run.status, "ok") << run.error;
  const Fit fit = fit_last_cycles((dir.path / "base").string(), f, 8);
  // Transmissibility sqrt(1 + (2 zeta r)^2) / sqrt((1 - r^2)^2 + (2 zeta r)^2).
  const double T = std::hypot(1, 2 * zeta * r) / std::hypot(1 - r * r, 2 * zeta * r);
  EXPECT_NEAR(fit.amplitude_m, T * Y, 0.01 * T * Y);
  EXPECT_LT(run.host_balance_residual, 1e-3);
}

// The peak a damper is judged against: for a force, F0 / (2 zeta k sqrt(1 - zeta^2)) at
// f_n sqrt(1 - 2 zeta^2), zeta that of the mass on the host's spring and dashpot.
TEST(Host, ThePeakSteadyAmplitudeIsTheTextbooksForAnyMass) {
  HostSpec h;
  h.mass_kg = 0.5, h.natural_frequency_hz = 40, h.damping_ratio = 0.05, h.force_amplitude_N = 2;
  for (double m : {0.5, 0.8, 2.0}) {  // the empty host, and with 0.3 kg and 1.5 kg held rigid
    const double k = h.stiffness_N_m(), zeta = h.damping_N_s_m() / (2 * std::sqrt(k * m));
    const double X = h.force_amplitude_N / (2 * zeta * k * std::sqrt(1 - zeta * zeta));
    EXPECT_NEAR(peak_steady_amplitude_m(h, m), X, 1e-9 * X) << "m = " << m;
  }
  HostSpec heavy = h;  // damped hard: the peak far below f_n (zeta 0.65: r = 0.39), or the static F0 / k (zeta 0.8)
  heavy.damping_ratio = 0.65;
  const double k = heavy.stiffness_N_m();
  EXPECT_NEAR(peak_steady_amplitude_m(heavy, heavy.mass_kg), 2 / (2 * 0.65 * k * std::sqrt(1 - 0.65 * 0.65)), 1e-9 / k);
  heavy.damping_ratio = 0.8;
  EXPECT_NEAR(peak_steady_amplitude_m(heavy, heavy.mass_kg), 2 / k, 1e-5 * 2 / k);
  h.excitation = "base", h.base_amplitude_m = 1e-4;  // transmissibility: no closed form this simple, but above 1 / (2 zeta)
  const double peak = peak_steady_amplitude_m(h, h.mass_kg);
  for (double f = 20; f < 60; f += 0.25) EXPECT_LE(steady_response(h, h.mass_kg, f).amplitude_m, peak * (1 + 1e-12));
  EXPECT_GT(peak, 1e-4 / (2 * 0.05));
}

TEST(Host, ABedThatNeverLeavesTheFloorIsARigidAddedMass) {
  const Dir dir;
  // 30 steel spheres (about 1 g) on a 5 g host at 40 Hz: the resonance moves ~9 % down. The force
  // keeps the box's acceleration below 0.3 g, so the bed rides on the floor; ringing decays as
  // exp(-zeta w t), e^-7 over the 24 cycles before the fit's last 8.
  const std::string particles = "count = 30\nseed = 3";
  const std::string host = "mass_kg = 0.005\nnatural_frequency_hz = 40\ndamping_ratio = 0.05\nforce_amplitude_N = 0.0015";
  const Scene probe = test::scene_from(host_scene(particles, host, 40, 1));
  const fs::path cache = dir.path / "cache";
  const RunResult first = run_in(probe, dir.path / "probe", cache);
  ASSERT_EQ(first.status, "ok") << first.error;
  const double M = 0.005, m = first.total_mass_kg, k = probe.host.stiffness_N_m();
  const double f_added = std::sqrt(k / (M + m)) / (2 * kPi), f_empty = 40;
  ASSERT_GT(f_empty / f_added - 1, 0.05) << "the bed must move the resonance measurably";
  // At three frequencies about the added-mass resonance, the rigid added mass's response within 1 %.
  for (const double ratio : {0.97, 1.0, 1.03}) {
    const double f = ratio * f_added;
    const Scene s = test::scene_from(host_scene(particles, host, f, 32));
    const fs::path out = dir.path / ("f" + std::to_string(ratio));
    const RunResult r = run_in(s, out, cache);
    ASSERT_EQ(r.status, "ok") << r.error;
    const Fit fit = fit_last_cycles(out.string(), f, 8);
    const HostResponse rigid = steady_response(s.host, M + m, f), empty = steady_response(s.host, M, f);
    EXPECT_NEAR(fit.amplitude_m, rigid.amplitude_m, 0.01 * rigid.amplitude_m) << "f / f_added = " << ratio;
    EXPECT_NEAR(fit.phase_rad, rigid.phase_rad, 0.03) << "f / f_added = " << ratio;
    EXPECT_GT(std::fabs(fit.amplitude_m - empty.amplitude_m), 0.2 * rigid.amplitude_m);  // not the empty host's
    EXPECT_LT(fit.amplitude_m * std::pow(2 * kPi * f, 2), 0.5 * 9.81) << "the bed must stay on the floor";
    // The books of both: the particles' ledger and the host's, and what passes between them.
    EXPECT_LT(r.energy_balance_residual, 0.01);
    EXPECT_LT(r.host_balance_residual, 1e-3);
    EXPECT_NEAR(r.host_end.particle_work_J, -r.totals.wall_work_J, 1e-3 * r.host_end.drive_work_J);
  }
}

// A host's run under run control stops once the host's amplitude is known: the per-cycle fits the
// run makes (run.h5 /cycles/host_amplitude_m, the series rheomap frf reads) are the textbook's steady
// amplitude once the ringing has died, and the run stops well before its maximum with the mean of
// its stationary cycles within the tolerance of it.
TEST(Host, RunControlStopsOnceTheHostsAmplitudeIsKnown) {
  Dir dir;
  const std::string host = "mass_kg = 0.5\nnatural_frequency_hz = 30\ndamping_ratio = 0.05\nforce_amplitude_N = 1";
  const double f = 28;
  const Scene s =
      test::scene_from(host_scene("count = 0", host, f, 400), {"run_control.mode=\"adaptive\"", "run_control.tolerance=0.01"});
  ASSERT_TRUE(s.run_control.adaptive());
  const RunResult r = run_in(s, dir.path / "adaptive", dir.path / "cache");
  ASSERT_EQ(r.status, "ok") << r.error;
  const double exact = steady_response(s.host, s.host.mass_kg, f).amplitude_m;
  EXPECT_EQ(r.stop, StopReason::Converged);
  EXPECT_LT(r.cycles.size(), 200u);
  EXPECT_GE(static_cast<int>(r.cycles.size()), s.run_control.min_stationary_cycles);
  std::vector<double> x, lag;
  for (const auto& c : r.cycles) x.push_back(c.host_amplitude_m), lag.push_back(c.host_lag_rad);
  // The ringing decays as exp(-zeta w t): after 30 cycles below 1e-4 of its start.
  EXPECT_NEAR(x.back(), exact, 1e-3 * exact);
  // The fit over the cycles it judged, which the analysis reports (measure_host_response with
  // judged_cycles), is within tolerance: the stop and the reported result are one fit.
  ASSERT_GT(r.judged_at_cycle, 0);
  ASSERT_LE(static_cast<std::size_t>(r.judged_at_cycle), x.size());
  const SteadyResponse a = steady_response_of(std::vector<double>(x.begin(), x.begin() + r.judged_at_cycle),
                                              std::vector<double>(lag.begin(), lag.begin() + r.judged_at_cycle));
  ASSERT_GE(a.amplitude_m.half_width, 0);
  EXPECT_LE(a.amplitude_m.half_width, 0.01 * a.amplitude_m.mean);
  EXPECT_NEAR(a.amplitude_m.mean, exact, 0.01 * exact);
  EXPECT_NEAR(a.lag_rad.mean, steady_response(s.host, s.host.mass_kg, f).phase_rad, 0.02);
  const RunReader file(run_file_path((dir.path / "adaptive").string()).string());
  EXPECT_EQ(file.cycles("host_amplitude_m"), x);
  // The same run at fixed length runs all its cycles, the fits the same cycle by cycle.
  const RunResult fixed =
      run_in(test::scene_from(host_scene("count = 0", host, f, 60)), dir.path / "fixed", dir.path / "cache");
  ASSERT_EQ(fixed.cycles.size(), 60u);
  for (std::size_t c = 0; c < r.cycles.size() && c < 60; ++c) EXPECT_NEAR(fixed.cycles[c].host_amplitude_m, x[c], 1e-9 * exact);
}

TEST(Host, ASectionThatContradictsItselfOrTheDriveNamesTheKey) {
  const std::string good = "mass_kg = 1\nnatural_frequency_hz = 40\nforce_amplitude_N = 1";
  EXPECT_NO_THROW(test::scene_from(host_scene("count = 0", good, 30, 4)));
  struct Case {
    std::string particles, host, extra, key;
  };
  for (const Case& c : {Case{"count = 0", good, "drive.amplitude_m=0.002", "drive.amplitude_m"},
                        Case{"count = 0", good, "host.base_amplitude_m=1e-4", "host.base_amplitude_m"},
                        Case{"count = 0", good, "output.energy_samples_per_cycle=4", "output.energy_samples_per_cycle"},
                        Case{"count = 0", "mass_kg = 1\nforce_amplitude_N = 1", "", "host.natural_frequency_hz"},
                        Case{"count = 0", "mass_kg = 1\nnatural_frequency_hz = 40", "", "host.force_amplitude_N"},
                        Case{"count = 0", "mass_kg = 1\nnatural_frequency_hz = 40\nexcitation = \"base\"", "",
                             "host.base_amplitude_m"},
                        Case{"count = 0", "mass_kg = -1\nnatural_frequency_hz = 40", "", "host.mass_kg"},
                        Case{"count = 0", good, "host.damping_ratio=1.5", "host.damping_ratio"},
                        Case{"count = 0", good, "host.excitation=\"shaker\"", "host.excitation"},
                        Case{"count = 0", good, "gravity.g_m_s2=[9.81, 0, 0]", "gravity.g_m_s2"},
                        Case{"count = 0", "mass_kg = 0\nforce_amplitude_N = 1", "", "host.force_amplitude_N"},
                        Case{"count = 0", "mass_kg = 0", "", "particles.count"}}) {
    std::vector<std::string> overrides;
    if (!c.extra.empty()) overrides.push_back(c.extra);
    try {
      test::scene_from(host_scene(c.particles, c.host, 30, 4), overrides);
      ADD_FAILURE() << c.key << ": accepted";
    } catch (const SceneError& e) {
      EXPECT_NE(std::string(e.what()).find(c.key), std::string::npos) << e.what();
    }
  }
}

}  // namespace
