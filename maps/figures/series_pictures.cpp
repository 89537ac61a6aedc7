#include "maps/figures/series_pictures.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>

#include "maps/figures/drawing_errors.hpp"
#include "render/chart.hpp"
#include "render/headless_context.hpp"
#include "render/image.hpp"
#include "sim/drive.hpp"
#include "sim/particles.hpp"
#include "sim/run_control.hpp"
#include "sim/run_reader.hpp"

namespace rheomap {
namespace fs = std::filesystem;

namespace {
constexpr int kCyclesShown = 4;  // the last cycles drawn sample by sample
}

int draw_series(const std::string& dir, const std::string& gl, int W, int H, bool quiet) {
  return exit_code_of_drawing([&] {
    const RunReader run((fs::path(dir) / "run.h5").string());
    const Scene& s = run.scene();
    const double g = norm(s.gravity_m_s2), mass = run.total_mass_kg(), weight = mass * g;
    const double f_hz = s.drive.driven() ? s.drive.frequency_hz : 0;
    const auto t = run.energy("time_s"), z_box = run.energy("container_z_m"), grav = run.energy("gravitational_J");
    const auto impulse = run.energy("wall_impulse_Ns");  // samples x walls x 3, cumulative
    const std::size_t n = t.size();
    if (n < 3) throw std::runtime_error(dir + "/run.h5: too few energy samples for a time series");
    // The last cycles, sample by sample (or the whole run when undriven or short).
    const double span = f_hz > 0 ? kCyclesShown / f_hz : t.back() - t.front();
    std::size_t first = 0;
    while (first + 2 < n && t[first] < t.back() - span) ++first;
    std::vector<double> cycles_x, box_mm, bed_mm, floor_force, lid_force;
    for (std::size_t k = first + 1; k < n; ++k) {
      const double dt = t[k] - t[k - 1];
      if (!(dt > 0)) continue;
      cycles_x.push_back(f_hz > 0 ? (t[k] - run.drive_start_s()) * f_hz : t[k]);
      box_mm.push_back(z_box[k] * 1e3);
      bed_mm.push_back(g > 0 && mass > 0 ? grav[k] / weight * 1e3 : 0.0);
      auto fz = [&](int wall) { return (impulse[k * kWalls * 3 + wall * 3 + 2] - impulse[(k - 1) * kWalls * 3 + wall * 3 + 2]) / dt; };
      floor_force.push_back(weight > 0 ? fz(kFloorWall) / weight : 0.0);
      lid_force.push_back(weight > 0 ? -fz(kLidWall) / weight : 0.0);
    }
    render::HeadlessContext ctx(render::parse_backend(gl), W, H);
    std::vector<render::Image> panels;
    const std::string x_title = f_hz > 0 ? "drive cycles since the drive started" : "time [s]";
    char head[160];
    std::snprintf(head, sizeof head, "A = %.3g mm, f = %.3g Hz, Γ = %.3g", s.drive.amplitude_m * 1e3, s.drive.frequency_hz,
                  drive::gamma(s.drive.amplitude_m, s.drive.frequency_hz, g));
    panels.push_back(render::draw_lines(ctx, std::string("Heights over the last cycles: ") + head, cycles_x, x_title, "height [mm]",
                                        {{"box floor", box_mm, {120, 120, 120}}, {"bed's centre of mass", bed_mm, {31, 119, 180}}}));
    panels.push_back(render::draw_lines(ctx, "Forces on the bed over its weight (each sample's mean)", cycles_x, x_title,
                                        "force / M g", {{"floor", floor_force, {44, 160, 44}}, {"lid (downwards)", lid_force, {214, 39, 40}}}));
    // Every driven cycle's wall work, with run control's reading of it.
    const auto work = run.cycles("wall_work_J");
    if (f_hz > 0 && work.size() >= 2) {
      const CycleSeries cs = cycle_series(work, drive::reference_energy_J(mass, s.drive.amplitude_m, s.drive.frequency_hz));
      std::vector<double> index, mean, lo, hi, cut;
      double top = 0, bottom = 0;
      for (double w : work) top = std::max(top, w), bottom = std::min(bottom, w);
      for (std::size_t c = 0; c < work.size(); ++c) {
        index.push_back(static_cast<double>(c + 1));
        const bool stationary = static_cast<int>(c) >= cs.stationary_from_cycle;
        const double m = cs.wall_work_J.mean, h = std::max(0.0, cs.wall_work_J.half_width);
        mean.push_back(stationary ? m : std::nan(""));
        lo.push_back(stationary ? m - h : std::nan(""));
        hi.push_back(stationary ? m + h : std::nan(""));
        cut.push_back(static_cast<int>(c) == cs.stationary_from_cycle ? top : static_cast<int>(c) + 1 == cs.stationary_from_cycle ? bottom : std::nan(""));
      }
      char title[200];
      std::snprintf(title, sizeof title, "Wall work per cycle: stationary from cycle %d, period %d cycle%s, mean %.3g J ± %.2g (95 %%)",
                    cs.stationary_from_cycle + 1, cs.period_cycles, cs.period_cycles == 1 ? "" : "s", cs.wall_work_J.mean,
                    std::max(0.0, cs.wall_work_J.half_width));
      panels.push_back(render::draw_lines(ctx, title, index, "driven cycle", "wall work [J]",
                                          {{"each cycle", work, {31, 119, 180}},
                                           {"stationary mean", mean, {214, 39, 40}},
                                           {"its 95 % interval", lo, {255, 152, 150}},
                                           {"", hi, {255, 152, 150}},
                                           {"warm-up cut", cut, {120, 120, 120}}}));
    }
    render::write_png(render::tile(panels, 1), (fs::path(dir) / "series.png").string());
    if (!quiet) std::printf("%s/series.png\n", dir.c_str());
  });
}

}  // namespace rheomap
