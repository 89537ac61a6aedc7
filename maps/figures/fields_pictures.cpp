// The coarse-grained fields as pictures: packing fraction with the mean flow, granular
// temperature, the mean flow's speed, and the packing fraction by drive phase as a strip of panels.
#include "maps/figures/fields_pictures.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <limits>

#include "maps/analysis/fields_file.hpp"
#include "maps/analysis/run_summary.hpp"
#include "maps/figures/drawing_errors.hpp"
#include "maps/figures/plane_labels.hpp"
#include "render/field_picture.hpp"
#include "render/plane_view.hpp"
#include "render/round_numbers.hpp"
#include "sim/drive.hpp"
#include "sim/h5.hpp"
#include "sim/run_reader.hpp"

namespace rheomap {
namespace fs = std::filesystem;

namespace {
// The value below which a fraction q of the finite cells lie; nan where there is none.
double percentile(const std::vector<double>& v, double q) {
  std::vector<double> f;
  for (double x : v)
    if (std::isfinite(x)) f.push_back(x);
  if (f.empty()) return std::nan("");
  const std::size_t at = static_cast<std::size_t>(q * (f.size() - 1));
  std::nth_element(f.begin(), f.begin() + static_cast<std::ptrdiff_t>(at), f.end());
  return f[at];
}
// A colour range's top: the 99th percentile of the finite cells (a few spheres thrown fast at the
// lid would otherwise put the whole bed in one shade); 1 where there is none.
double robust_max(const std::vector<double>& v) {
  const double top = percentile(v, 0.99);
  return top > 0 ? top : 1.0;
}
}  // namespace

FieldScale field_colour_scale(const std::vector<double>& v) {
  const double hi = robust_max(v), lo = percentile(v, 0.01), median = percentile(v, 0.5);
  // A hot floor under a cold cluster spans decades: a linear scale draws the cluster in one shade.
  if (lo > 0 && (hi / lo > kLogScaleSpan || hi / median > kMedianSpan)) return {std::max(lo, hi / kLogScaleDepth), hi, true};
  return {0.0, hi, false};
}

double packing_colour_top(const std::vector<double>& phi) {
  const double top = robust_max(phi);
  return top < kDilutePackingFraction ? render::one_two_five_at_least(top) : kPackingColourTop;
}

int draw_fields(const std::string& dir, const std::string& gl, int W, int H, bool quiet) {
  const fs::path path = FieldsFile::in(dir);
  return exit_code_of_drawing([&] {
    if (!fs::exists(path)) throw h5::Error(path.string() + ": missing; run `rheomap analyze " + dir + "` first");
    const RunReader run((fs::path(dir) / "run.h5").string());
    const Scene& s = run.scene();
    const FieldsFile f = FieldsFile::read(path);
    const int nx = f.nx, nz = f.nz, bins = f.phase_bins;
    const render::PlaneGrid grid{nx, nz, 0, 0, f.dx_m, f.dz_m};
    char title[280];
    std::string phase, summary_phase;
    if (const auto summary = RunSummary::read(RunSummary::in(dir)); summary && summary->phase())
      summary_phase = phase_words(*summary), phase = ", " + summary_phase;
    auto titled = [&](const char* what, const std::string& after = "") {
      std::snprintf(title, sizeof title, "%s, time-averaged over %zu frames: A = %.3g mm, f = %.3g Hz%s%s", what, run.frames(),
                    s.drive.amplitude_m * 1e3, s.drive.frequency_hz, phase.c_str(), after.c_str());
      return std::string(title);
    };
    fs::create_directories(fs::path(dir) / "fields");
    render::HeadlessContext ctx(render::parse_backend(gl), W, H);
    render::FieldStyle st;
    st.box_width_m = s.container.size_m.x;
    st.box_height_m = s.container.size_m.z;
    const auto& phi = f.time_averaged.at("packing_fraction");
    // One scale for every bed, but a dilute gas (one dark shade on it) to its own top, said in the title.
    const double phi_hi = packing_colour_top(phi);
    const bool dilute = phi_hi < kPackingColourTop;
    const std::string dilute_note = dilute ? "; dilute, coloured to its own top" : "";
    st.quantity = "φ [-]";
    st.lo = 0;
    st.hi = phi_hi;
    // The mean flow: the mass-weighted time average in the box's frame, <rho u> / <rho>, whose
    // vertical flux through any height is zero over a period (each phase bin weighted alike drew a
    // bouncing bed's dilated upstroke as a drift of the whole bed).
    // Arrows where there is a bed (phi >= 0.1): a few ballistic spheres make no mean flow.
    auto vx = f.time_averaged.at("velocity_x"), vz = f.time_averaged.at("velocity_z");
    bool dense = false;
    double fastest = 0;
    for (std::size_t k = 0; k < vx.size(); ++k)
      if (!(phi[k] >= 0.1)) vx[k] = vz[k] = 0;
      else if (std::isfinite(vx[k]) && std::isfinite(vz[k])) dense = true, fastest = std::max(fastest, std::hypot(vx[k], vz[k]));
    // Arrows scaled to the fastest would draw a resting bed's 1e-6 m/s like a roll: below a hundredth
    // of the drive's speed A omega (undriven: of sqrt(g d), a sphere's fall by its size) no arrows,
    // and the title says why (a gas has no cell dense enough at all).
    constexpr double kFlowShown = 0.01;
    const bool driven = s.drive.driven();
    const double drive_speed = driven ? drive::peak_box_speed_m_s(s.drive.amplitude_m, s.drive.frequency_hz)
                                      : std::sqrt(norm(s.gravity_m_s2) * s.particles.mean_diameter_m());
    const bool flow = dense && fastest > kFlowShown * drive_speed;
    if (!flow) std::fill(vx.begin(), vx.end(), 0.0), std::fill(vz.begin(), vz.end(), 0.0);
    char slow[96];
    std::snprintf(slow, sizeof slow, "no arrows: mean flow < %g %% of %s", 100 * kFlowShown, driven ? "A ω" : "√(g d)");
    st.title = titled(flow ? "Packing fraction φ and the mean flow" : "Packing fraction φ", dilute_note);
    st.no_arrows_note = flow ? "" : dense ? slow : "no arrows: no cell dense enough";
    render::write_png(render::draw_field(ctx, grid, phi, vx, vz, st),
                      (fs::path(dir) / "fields" / "packing_fraction.png").string());
    st.no_arrows_note.clear();  // the other fields have no arrows to explain
    // Temperature and speed each on its own robust range, on a log scale where that spans decades.
    auto draw_scaled = [&](const std::vector<double>& v, const char* quantity, const char* what, const char* file) {
      const FieldScale scale = field_colour_scale(v);
      st.quantity = quantity;
      st.lo = scale.lo, st.hi = scale.hi, st.log_scale = scale.log;
      st.title = titled(scale.log ? (std::string(what) + " (log scale)").c_str() : what);
      render::write_png(render::draw_field(ctx, grid, v, {}, {}, st), (fs::path(dir) / "fields" / file).string());
    };
    draw_scaled(f.time_averaged.at("temperature"), "T [m²/s²]", "Granular temperature T", "temperature.png");
    // |u| of the mass-weighted mean velocity in the box's frame, u = <p> / <m>: the mean flow's speed, not the spheres'
    // mean speed (their fluctuations are the temperature).
    draw_scaled(f.time_averaged.at("speed"), "|u| [m/s]", "Speed of the mean flow |u|", "speed.png");
    // By drive phase over the motion's period (a bed landing every second cycle is seen landing):
    // a panel per bin, a row of four (one cycle: two rows) or a row per cycle, one colour range, the
    // point named above them.
    const auto& phi_bins = f.period_packing_fraction;
    {
      const int period = f.period_cycles, panels = period * bins, columns = period == 1 ? 4 : bins;
      const int rows = (panels + columns - 1) / columns;
      const double lx = s.container.size_m.x, lz = s.container.size_m.z, gx = 0.12 * lx, gz = 0.35 * lz;
      const int PW = period == 1 ? 1600 : 2400;  // the panels' height from their width: the box's own shape
      const int PH = 130 + static_cast<int>(rows * (PW - 200.0) / columns * (lz + gz) / (lx + gx));
      render::HeadlessContext canvas(render::parse_backend(gl), PW, PH);
      render::PlaneView view(canvas, {0, 0, columns * (lx + gx), rows * (lz + gz)}, {30, 40, PW - 170, PH - 90});
      const int font = 16;
      for (int b = 0; b < panels; ++b) {
        const int col = b % columns, row = rows - 1 - b / columns;
        const double x0 = col * (lx + gx), z0 = row * (lz + gz);
        std::vector<double> one(phi_bins.begin() + static_cast<long>(b) * nx * nz, phi_bins.begin() + static_cast<long>(b + 1) * nx * nz);
        view.add_scalar_field({nx, nz, x0, z0, f.dx_m, f.dz_m}, one, render::ColourMap::Sequential, 0, phi_hi);
        view.add_rectangle({x0, z0, x0 + lx, z0 + lz}, {40, 40, 40}, 1.5);
        char caption[64];
        const int in_cycle = b % bins;
        if (period == 1)
          std::snprintf(caption, sizeof caption, "%.0f–%.0f° of the cycle", 360.0 * in_cycle / bins, 360.0 * (in_cycle + 1) / bins);
        else
          std::snprintf(caption, sizeof caption, "cycle %d of %d, %.0f–%.0f°", b / bins + 1, period, 360.0 * in_cycle / bins,
                        360.0 * (in_cycle + 1) / bins);
        view.add_text(caption, static_cast<int>(view.px_x(x0)), static_cast<int>(view.px_y(z0 + lz)) + 6, font, {20, 20, 20});
      }
      char head[320];
      const std::string where = summary_phase.empty() ? "" : ", " + summary_phase;
      const std::string over = period == 1 ? "of the drive cycle" : "of each of the " + std::to_string(period) + " cycles of the motion's period";
      std::snprintf(head, sizeof head, "Packing fraction φ at each %s %s: A = %.3g mm, f = %.3g Hz, Γ = %.3g%s%s",
                    bins == 8 ? "eighth" : "phase bin", over.c_str(), s.drive.amplitude_m * 1e3, s.drive.frequency_hz,
                    drive::gamma(s.drive.amplitude_m, s.drive.frequency_hz, norm(s.gravity_m_s2)), where.c_str(),
                    dilute_note.c_str());
      view.add_text(head, 30, PH - 45, 20, {20, 20, 20});
      char box[96];
      std::snprintf(box, sizeof box, "each panel: the box, %.0f mm x %.0f mm (x across, z up), in its own frame", lx * 1e3, lz * 1e3);
      view.add_text(box, 30, 12, 15, {60, 60, 60});
      view.add_colour_bar(render::ColourMap::Sequential, 0, phi_hi, "φ [-]", {PW - 140, 80, PW - 60, PH - 110});
      render::write_png(view.render(), (fs::path(dir) / "fields" / "packing_fraction_by_phase.png").string());
    }
    if (!quiet) std::printf("%s/fields/: packing_fraction, temperature, speed, packing_fraction_by_phase (.png)\n", dir.c_str());
  });
}

}  // namespace rheomap
