#include "maps/figures/series_pictures.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <numbers>

#include "maps/figures/drawing_errors.hpp"
#include "render/chart.hpp"
#include "render/headless_context.hpp"
#include "render/image.hpp"
#include "render/plane_view.hpp"
#include "sim/drive.hpp"
#include "sim/particles.hpp"
#include "sim/run_control.hpp"
#include "sim/run_reader.hpp"

namespace rheomap {
namespace fs = std::filesystem;

namespace {
constexpr int kCyclesShown = 4;  // the last cycles drawn sample by sample

// The volume of a sphere (centre z0, radius r) between the planes z = a and z = b (a < b).
double slab_volume(double z0, double r, double a, double b) {
  const double lo = std::max(a, z0 - r), hi = std::min(b, z0 + r);
  if (!(hi > lo)) return 0;
  auto primitive = [&](double z) { return r * r * z - std::pow(z - z0, 3) / 3; };
  return std::numbers::pi * (primitive(hi) - primitive(lo));
}

// phi(z, t): each recorded frame's packing fraction in horizontal slabs of half a diameter, in the
// box's frame (z from its floor), drawn with time across.
void draw_space_time(const RunReader& run, render::HeadlessContext& ctx, const std::string& head, const fs::path& file) {
  const Scene& s = run.scene();
  const std::size_t frames = run.frames();
  if (frames < 2) return;
  double d = 0;
  for (double r : run.radius_m()) d = std::max(d, 2 * r);
  const double lx = s.container.size_m.x, ly = s.container.size_m.y, lz = s.container.size_m.z;
  const int bins = std::max(4, static_cast<int>(std::lround(lz / (0.5 * d))));
  const double dz = lz / bins, slab = lx * ly * dz;
  std::vector<double> phi(static_cast<std::size_t>(bins) * frames, 0.0);  // row k: height bin, column: frame
  for (std::size_t f = 0; f < frames; ++f) {
    const RunFrame fr = run.frame(f);
    for (std::size_t p = 0; p < run.particles(); ++p) {
      const double z = fr.position[3 * p + 2] - fr.box_z_m, r = run.radius_m()[p];
      const int k0 = std::max(0, static_cast<int>(std::floor((z - r) / dz))), k1 = std::min(bins - 1, static_cast<int>(std::floor((z + r) / dz)));
      for (int k = k0; k <= k1; ++k) phi[static_cast<std::size_t>(k) * frames + f] += slab_volume(z, r, k * dz, (k + 1) * dz) / slab;
    }
  }
  const int W = ctx.width(), H = ctx.height();
  const double ww = 1.6, wh = 1.0;
  render::PlaneView view(ctx, {0, 0, ww, wh}, {std::max(110, W / 10), std::max(70, H / 8), W - std::max(170, W / 7), H - std::max(60, H / 9)});
  view.add_scalar_field({static_cast<int>(frames), bins, 0, 0, ww / frames, wh / bins}, phi, render::ColourMap::Sequential, 0, 0.65);
  view.add_rectangle({0, 0, ww, wh}, {40, 40, 40}, 1.5);
  // Time in drive cycles, as series.png's: the frames lie in cycles c0 .. c1 - 1 (counted from 0).
  const int c0 = run.cycle_of_frame(0), c1 = run.cycle_of_frame(frames - 1) + 1;
  view.add_axes({0, 0, ww, wh}, c0, c1, 0, lz * 1e3, "drive cycle", "", std::min(9, c1 - c0 + 1), 6);
  view.add_text("height above the floor [mm]", static_cast<int>(view.px_x(0)) - 10, static_cast<int>(view.px_y(wh)) + 10,
                std::max(render::kSmallestFontPx, H / 45), {25, 25, 25}, 0);
  view.add_colour_bar(render::ColourMap::Sequential, 0, 0.65, "φ [-]",
                      {W - std::max(150, W / 8), static_cast<int>(view.px_y(0)), W - std::max(80, W / 16), static_cast<int>(view.px_y(wh))});
  view.add_text("Packing fraction φ(z, t) across the box, every recorded frame: " + head, std::max(110, W / 10), H - std::max(30, H / 16),
                std::max(14, H / 40), {20, 20, 20});
  render::write_png(view.render(), file.string());
}
}  // namespace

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
    const std::string x_title = f_hz > 0 ? "drive cycle" : "time [s]";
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
      std::vector<render::Series> lines = {{"each cycle", work, {31, 119, 180}},
                                           {"stationary mean", mean, {214, 39, 40}},
                                           {"its 95 % interval", lo, {255, 152, 150}},
                                           {"", hi, {255, 152, 150}}};
      if (cs.stationary_from_cycle > 0) lines.push_back({"warm-up cut", cut, {120, 120, 120}});
      panels.push_back(render::draw_lines(ctx, title, index, x_title, "wall work [J]", lines));
    }
    render::write_png(render::tile(panels, 1), (fs::path(dir) / "series.png").string());
    draw_space_time(run, ctx, head, fs::path(dir) / "space_time.png");
    if (!quiet) std::printf("%s/series.png, %s/space_time.png\n", dir.c_str(), dir.c_str());
  });
}

}  // namespace rheomap
