// The coarse-grained fields as pictures: packing fraction with the mean flow, granular
// temperature, mean speed, and the packing fraction by drive phase as a strip of panels.
#include "maps/figures/fields_pictures.hpp"

#include <cmath>
#include <filesystem>
#include <limits>

#include "maps/analysis/fields_file.hpp"
#include "maps/analysis/run_summary.hpp"
#include "maps/figures/drawing_errors.hpp"
#include "render/field_picture.hpp"
#include "sim/h5.hpp"
#include "sim/run_reader.hpp"

namespace rheomap {
namespace fs = std::filesystem;

int draw_fields(const std::string& dir, const std::string& gl, int W, int H, bool quiet) {
  const fs::path path = FieldsFile::in(dir);
  return exit_code_of_drawing([&] {
    if (!fs::exists(path)) throw h5::Error(path.string() + ": missing; run `rheomap analyze " + dir + "` first");
    const RunReader run((fs::path(dir) / "run.h5").string());
    const Scene& s = run.scene();
    const FieldsFile f = FieldsFile::read(path);
    const int nx = f.nx, nz = f.nz, bins = f.phase_bins;
    const render::PlaneGrid grid{nx, nz, 0, 0, f.dx_m, f.dz_m};
    auto finite_max = [](const std::vector<double>& v) {
      double m = 0;
      for (double x : v)
        if (std::isfinite(x)) m = std::max(m, x);
      return m > 0 ? m : 1.0;
    };
    // Arrows every few cells, so they can be read.
    auto thin = [&](std::vector<double> v) {
      const int step = std::max(1, nx / 25);
      for (int k = 0; k < nz; ++k)
        for (int i = 0; i < nx; ++i)
          if (i % step != step / 2 || k % step != step / 2 || !std::isfinite(v[k * nx + i])) v[k * nx + i] = 0;
      return v;
    };
    char title[200];
    std::string phase;
    if (const auto summary = RunSummary::read(RunSummary::in(dir)); summary && summary->phase())
      phase = "   " + phase_name(*summary->phase());
    std::snprintf(title, sizeof title, "A = %.3g mm   f = %.3g Hz   time-averaged over %zu frames%s", s.drive.amplitude_m * 1e3,
                  s.drive.frequency_hz, run.frames(), phase.c_str());
    fs::create_directories(fs::path(dir) / "fields");
    render::HeadlessContext ctx(render::parse_backend(gl), W, H);
    render::FieldStyle st;
    st.box_width_m = s.container.size_m.x;
    st.box_height_m = s.container.size_m.z;
    st.title = title;
    const auto& phi = f.time_averaged.at("packing_fraction");
    st.quantity = "packing fraction [-]";
    st.lo = 0;
    st.hi = 0.65;
    // The mean flow: each drive-phase bin's mean velocity, bins weighted alike (a mass-weighted time
    // average would credit each cell with the velocity the bouncing bed has when it fills the cell).
    auto bin_mean = [&](const char* name) {
      const auto& all = f.phase_binned.at(name);  // bins x nz x nx
      std::vector<double> out(static_cast<std::size_t>(nx) * nz, 0.0), n(out.size(), 0.0);
      for (int b = 0; b < bins; ++b)
        for (std::size_t c = 0; c < out.size(); ++c)
          if (std::isfinite(all[b * out.size() + c])) out[c] += all[b * out.size() + c], n[c] += 1;
      for (std::size_t c = 0; c < out.size(); ++c) out[c] = n[c] == bins ? out[c] / bins : 0.0;
      return out;
    };
    // Arrows where there is a bed (phi >= 0.1): a few ballistic spheres make no mean flow.
    auto vx = thin(bin_mean("velocity_x")), vz = thin(bin_mean("velocity_z"));
    for (std::size_t k = 0; k < vx.size(); ++k)
      if (!(phi[k] >= 0.1)) vx[k] = vz[k] = 0;
    double vmax = 0;
    for (std::size_t k = 0; k < vx.size(); ++k) vmax = std::max(vmax, std::hypot(vx[k], vz[k]));
    st.arrow_m_per_unit = vmax > 0 ? 0.9 * std::max(1, nx / 25) * grid.dx / vmax : 0;  // longest = arrow spacing
    render::write_png(render::draw_field(ctx, grid, phi, vx, vz, st),
                      (fs::path(dir) / "fields" / "packing_fraction.png").string());
    st.arrow_m_per_unit = 0;
    const auto& temp = f.time_averaged.at("temperature");
    st.quantity = "granular temperature [m^2/s^2]";
    st.hi = finite_max(temp);
    render::write_png(render::draw_field(ctx, grid, temp, {}, {}, st), (fs::path(dir) / "fields" / "temperature.png").string());
    const auto& speed = f.time_averaged.at("speed");
    st.quantity = "mean speed [m/s]";
    st.hi = finite_max(speed);
    render::write_png(render::draw_field(ctx, grid, speed, {}, {}, st), (fs::path(dir) / "fields" / "speed.png").string());
    // By drive phase: one small panel per bin, on one colour range.
    const auto& phi_bins = f.phase_binned.at("packing_fraction");
    render::HeadlessContext small(render::parse_backend(gl), W / 2 - W / 2 % 2, H / 2 - H / 2 % 2);
    std::vector<render::Image> panels;
    st.quantity = "packing fraction [-]";
    st.lo = 0;
    st.hi = 0.65;
    for (int b = 0; b < bins; ++b) {
      std::vector<double> one(phi_bins.begin() + static_cast<long>(b) * nx * nz,
                              phi_bins.begin() + static_cast<long>(b + 1) * nx * nz);
      std::snprintf(title, sizeof title, "drive phase %d/%d: %.0f-%.0f deg", b + 1, bins, 360.0 * b / bins,
                    360.0 * (b + 1) / bins);
      st.title = title;
      panels.push_back(render::draw_field(small, grid, one, {}, {}, st));
    }
    render::write_png(render::tile(panels, 4), (fs::path(dir) / "fields" / "packing_fraction_by_phase.png").string());
    if (!quiet) std::printf("%s/fields/: packing_fraction, temperature, speed, packing_fraction_by_phase (.png)\n", dir.c_str());
  });
}

}  // namespace rheomap
