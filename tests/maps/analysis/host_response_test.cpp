// The host's frequency response read from its runs: the peak between grid points, the reduction
// against the same mass held rigid, and the steady response a summary carries for rheomap frf.
#include "maps/analysis/host_response.hpp"

#include <unistd.h>

#include <cmath>
#include <filesystem>

#include <gtest/gtest.h>

#include "maps/analysis/run_analysis.hpp"
#include "maps/analysis/run_summary.hpp"

namespace rheomap {
namespace {

HostSpec paper_host() {
  HostSpec h;
  h.mass_kg = 0.5, h.natural_frequency_hz = 30, h.damping_ratio = 0.02, h.force_amplitude_N = 1;
  return h;
}

// Runs that are the exact response of mass M + m, sampled on a 1 Hz grid.
std::vector<MeasuredResponse> sampled(const HostSpec& h, double mass_kg, double from_hz, int points) {
  std::vector<MeasuredResponse> p;
  for (int k = 0; k < points; ++k) {
    MeasuredResponse q;
    q.frequency_hz = from_hz + k;
    q.amplitude_m = steady_response(h, mass_kg, q.frequency_hz).amplitude_m, q.amplitude_half_width_m = 0;
    q.stationary = true;
    p.push_back(q);
  }
  return p;
}

// A bed that moves as a rigid mass takes nothing off the peak: read on a grid as coarse as the
// worked case's (1 Hz across a 1.2 Hz half-power band), its peak is the exact one and so its
// reduction 0; the peak's frequency the exact f0 sqrt(1 - 2 zeta'^2).
TEST(HostResponse, ARigidMassReadOnACoarseGridHasTheExactPeakAndNoReduction) {
  const HostSpec h = paper_host();
  for (const double m : {0.0, 0.033, 0.065, 0.13}) {
    const double M = h.mass_kg + m;
    for (const double from : {24.0, 24.4, 24.7}) {  // the resonance anywhere between grid points
      const FrequencyResponse r = frequency_response(h, m, sampled(h, M, from, 9));
      const double exact = peak_steady_amplitude_m(h, M);
      EXPECT_NEAR(r.peak_amplitude_m, exact, 1e-9 * exact) << "m = " << m << ", from " << from;
      EXPECT_NEAR(r.rigid_peak_m, exact, 1e-9 * exact);
      EXPECT_NEAR(r.reduction_vs_rigid(), 0, 1e-9) << "m = " << m << ", from " << from;
      const double zeta = h.damping_ratio * std::sqrt(h.mass_kg / M);  // the same dashpot on M + m
      EXPECT_NEAR(r.peak_hz, r.rigid_hz * std::sqrt(1 - 2 * zeta * zeta), 1e-6 * r.rigid_hz);
      EXPECT_NEAR(r.zeta_from_peak, zeta, 1e-6 * zeta);
    }
  }
  // A damped response: a lower peak than the rigid mass's, read as a reduction of that size.
  const double m = 0.065;
  std::vector<MeasuredResponse> damped = sampled(h, h.mass_kg + m, 24, 9);
  for (auto& q : damped) q.amplitude_m *= 0.5;
  EXPECT_NEAR(frequency_response(h, m, damped).reduction_vs_rigid(), 0.5, 1e-9);
}

// What a host's analysis measured travels in summary.json, so rheomap frf needs no run file: the
// steady response read back is the one written, an interval left out reads as none, and a summary
// without one (no host, or analysed before it was written) has none.
TEST(HostResponse, ASummaryCarriesTheSteadyResponseItsAnalysisMeasured) {
  RunAnalysis a;
  MeasuredResponse m;
  m.frequency_hz = 29, m.amplitude_m = 1.016e-3, m.amplitude_half_width_m = 1e-6, m.lag_rad = 1.3, m.lag_half_width_rad = -1;
  m.cycles = 48, m.warm_up_cycles = 12, m.stationary = true;
  a.host_response = m;
  const auto dir = std::filesystem::temp_directory_path() / ("rheomap_host_summary_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  RunSummary s;
  s.add_analysis(a, {});
  s.write(RunSummary::in(dir));
  const auto back = RunSummary::read(RunSummary::in(dir))->host_response();
  ASSERT_TRUE(back);
  EXPECT_EQ(back->frequency_hz, 29);
  EXPECT_EQ(back->amplitude_m, 1.016e-3);
  EXPECT_EQ(back->amplitude_half_width_m, 1e-6);
  EXPECT_EQ(back->lag_rad, 1.3);
  EXPECT_LT(back->lag_half_width_rad, 0);
  EXPECT_EQ(back->cycles, 48);
  EXPECT_EQ(back->warm_up_cycles, 12);
  EXPECT_TRUE(back->stationary);
  a.host_response.reset();  // analysed again without a host: the old response goes
  s.add_analysis(a, {});
  EXPECT_FALSE(s.host_response());
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace rheomap
