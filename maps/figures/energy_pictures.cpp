#include "maps/figures/energy_pictures.hpp"

#include <cmath>
#include <filesystem>
#include <numbers>

#include "maps/analysis/damping.hpp"
#include "maps/analysis/run_summary.hpp"
#include "maps/figures/drawing_errors.hpp"
#include "render/chart.hpp"
#include "sim/drive.hpp"
#include "sim/run_reader.hpp"

namespace rheomap {
namespace fs = std::filesystem;

int draw_energy(const std::string& dir, const std::string& gl, int W, int H, bool quiet) {
  return exit_code_of_drawing([&] {
    const RunReader run((fs::path(dir) / "run.h5").string());
    const Scene& s = run.scene();
    // Judged as the analysis judged it (the cycles of a converged stop): the same period as fields.h5's.
    const auto summary = RunSummary::read(RunSummary::in(dir));
    const DampingMeasures d = damping_measures(run, summary ? summary->judged_cycles() : 0);
    const char* channels[] = {"normal_damping_J", "tangential_damping_J", "sliding_J", "rolling_J"};
    const char* labels[] = {"normal damping", "tangential damping", "Coulomb sliding", "rolling friction"};
    const render::Rgb colours[] = {{31, 119, 180}, {255, 127, 14}, {44, 160, 44}, {214, 39, 40}};
    fs::create_directories(fs::path(dir) / "energy");
    render::HeadlessContext ctx(render::parse_backend(gl), W, H);
    char title[200];

    // Dissipation per recorded cycle, by channel.
    std::vector<double> cycles;
    for (int c = d.first_cycle; c <= d.last_cycle; ++c) cycles.push_back(c + 1);  // counted from 1, as series.png's
    std::vector<render::Series> bars;
    for (int q = 0; q < 4; ++q) {
      const auto v = run.cycles(channels[q]);
      bars.push_back({labels[q], std::vector<double>(v.begin() + d.first_cycle, v.begin() + d.last_cycle + 1), colours[q]});
    }
    // The window said: series.png's mean wall work is over the stationary cycles, this over the recorded ones.
    std::snprintf(title, sizeof title,
                  "Dissipation per cycle by channel   A = %.3g mm, f = %.3g Hz   (dissipated %.3g J/cycle over cycles %d-%d)",
                  s.drive.amplitude_m * 1e3, s.drive.frequency_hz, d.dissipated_per_cycle_J.mean, d.first_cycle + 1, d.last_cycle + 1);
    render::write_png(render::draw_stacked_bars(ctx, title, cycles, "drive cycle", "dissipated [J]", bars),
                      (fs::path(dir) / "energy" / "dissipation_by_channel.png").string());

    // Over the motion's period (one cycle, or the 2-4 a period-doubled bed repeats over) averaged
    // over the recorded periods: powers and the bed's energies by drive phase.
    const int period_cycles = d.motion_period_cycles(), bins = 32 * period_cycles;
    const auto t = run.energy("time_s");
    const double omega = drive::omega_rad_s(s.drive.frequency_hz), period = 1.0 / s.drive.frequency_hz;
    const double t0 = run.drive_start_s() + d.first_cycle * period, t1 = run.drive_start_s() + (d.last_cycle + 1) * period;
    const double span = 2 * std::numbers::pi * period_cycles;
    auto bin_of = [&](double tm) {
      const double ph = std::fmod(omega * tm, span);  // as the analysis bins the period (maps/analysis/run_analysis.cpp)
      return std::min(bins - 1, static_cast<int>(ph / span * bins));
    };
    // Bin centres, closed over the period: the curves are periodic, so its ends take the mean of
    // the first and last bins. One cycle in degrees; a longer period in cycles.
    const double span_x = period_cycles == 1 ? 360.0 : period_cycles;
    const std::string x_title = period_cycles == 1 ? "drive phase [deg]" : "drive cycles into the period";
    std::vector<double> phase_deg = {0.0};
    for (int b = 0; b < bins; ++b) phase_deg.push_back(span_x * (b + 0.5) / bins);
    phase_deg.push_back(span_x);
    auto closed = [](std::vector<double> v) {
      const double ends = 0.5 * (v.front() + v.back());
      v.insert(v.begin(), ends);
      v.push_back(ends);
      return v;
    };
    auto rate_by_phase = [&](const std::vector<double>& cum) {
      std::vector<double> sum(bins, 0.0), n(bins, 0.0);
      for (std::size_t k = 1; k < t.size(); ++k) {
        const double tm = 0.5 * (t[k] + t[k - 1]);
        if (tm < t0 || tm >= t1) continue;
        sum[bin_of(tm)] += (cum[k] - cum[k - 1]) / (t[k] - t[k - 1]);
        n[bin_of(tm)] += 1;
      }
      for (int b = 0; b < bins; ++b) sum[b] = n[b] > 0 ? sum[b] / n[b] : 0.0;
      return closed(sum);
    };
    std::vector<render::Series> power = {{"walls (input)", rate_by_phase(run.energy("wall_work_J")), {30, 30, 30}}};
    for (int q = 0; q < 4; ++q) power.push_back({labels[q], rate_by_phase(run.energy(channels[q])), colours[q]});
    const std::string over = period_cycles == 1 ? "one drive cycle" : "the motion's period of " + std::to_string(period_cycles) + " cycles";
    std::snprintf(title, sizeof title, "Power over %s (mean of cycles %d-%d): A = %.3g mm, f = %.3g Hz", over.c_str(),
                  d.first_cycle + 1, d.last_cycle + 1, s.drive.amplitude_m * 1e3, s.drive.frequency_hz);
    render::write_png(render::draw_lines(ctx, title, phase_deg, x_title + "  (z_box = A sin(ω t))", "power [W]", power),
                      (fs::path(dir) / "energy" / "power_over_cycle.png").string());

    auto value_by_phase = [&](const std::vector<double>& v, double offset) {
      std::vector<double> sum(bins, 0.0), n(bins, 0.0);
      for (std::size_t k = 0; k < t.size(); ++k) {
        if (t[k] < t0 || t[k] >= t1) continue;
        sum[bin_of(t[k])] += v[k] - offset;
        n[bin_of(t[k])] += 1;
      }
      for (int b = 0; b < bins; ++b) sum[b] = n[b] > 0 ? sum[b] / n[b] : 0.0;
      return closed(sum);
    };
    auto kin = run.energy("kinetic_J");
    const auto rot = run.energy("rotational_J");
    for (std::size_t k = 0; k < kin.size(); ++k) kin[k] += rot[k];
    const auto grav = run.energy("gravitational_J");
    double gmin = grav[0];
    for (std::size_t k = 0; k < t.size(); ++k)
      if (t[k] >= t0 && t[k] < t1) gmin = std::min(gmin, grav[k]);
    std::vector<render::Series> energy = {{"kinetic + rotational", value_by_phase(kin, 0), {148, 103, 189}},
                                          {"potential (above min.)", value_by_phase(grav, gmin), {140, 86, 75}}};
    std::snprintf(title, sizeof title, "The bed's energy over %s (mean of cycles %d-%d): A = %.3g mm, f = %.3g Hz", over.c_str(),
                  d.first_cycle + 1, d.last_cycle + 1, s.drive.amplitude_m * 1e3, s.drive.frequency_hz);
    render::write_png(render::draw_lines(ctx, title, phase_deg, x_title, "energy [J]", energy),
                      (fs::path(dir) / "energy" / "energy_over_cycle.png").string());
    if (!quiet) std::printf("%s/energy/: dissipation_by_channel, power_over_cycle, energy_over_cycle (.png)\n", dir.c_str());
  });
}

}  // namespace rheomap
