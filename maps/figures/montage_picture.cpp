// The paper's visual method: a snapshot per point, framed in its phase's colour, psi above it, the
// points placed on the plane's grid; the spheres coloured by their speed relative to the box in
// units of the box's peak speed A omega, one scale for every tile, so a gas layer reads as such.
#include <cmath>
#include <cstdio>

#include "maps/figures/sweep_pictures.hpp"
#include "render/headless_context.hpp"
#include "render/image.hpp"
#include "render/snapshot.hpp"
#include "sim/drive.hpp"
#include "sim/run_reader.hpp"

namespace rheomap {
namespace fs = std::filesystem;

namespace {

constexpr int kTileW = 336, kTileH = 200;  // the box and its travel fill a tile
constexpr double kTopSpeed = 1.0;          // |v - v_box| / (A omega) at the top of the colour scale

// A point's last frame, drawn from its run.h5; kept beside it as montage_tile.png so that the
// montage can be redrawn where the run files were removed to save space (a map copied home without
// them, a sweep carried between machines). The border, which shows the phase, is drawn afresh.
render::Image point_tile(render::HeadlessContext& ctx, const fs::path& point_dir) {
  const fs::path run_file = point_dir / "run.h5", tile = point_dir / "montage_tile.png";
  if (!fs::exists(run_file)) {
    if (!fs::exists(tile)) return {};
    render::Image img = render::read_png(tile.string());
    return img.width == kTileW && img.height == kTileH ? img : render::Image{};  // an older layout's tile is not used
  }
  const RunReader run(run_file.string());
  if (run.frames() == 0) return {};
  const Scene& sc = run.scene();
  render::SnapshotStyle st;
  st.box_width_m = sc.container.size_m.x;
  st.box_height_m = sc.container.size_m.z;
  st.travel_m = sc.drive.driven() ? sc.drive.amplitude_m : 0.0;
  st.thumbnail = true;
  st.quantity = "|v − v_box| / (A ω)";
  st.lo = 0, st.hi = kTopSpeed;
  render::SnapshotRenderer draw(ctx, st);
  const RunFrame f = run.frame(run.frames() - 1);
  const double peak = sc.drive.driven() ? drive::peak_box_speed_m_s(sc.drive.amplitude_m, sc.drive.frequency_hz) : 1.0;
  std::vector<float> x(run.particles()), z(run.particles()), r(run.radius_m().begin(), run.radius_m().end()), speed(x.size());
  for (std::size_t k = 0; k < x.size(); ++k) {
    x[k] = f.position[3 * k], z[k] = f.position[3 * k + 2];
    const float* u = &f.velocity[3 * k];
    const double w = u[2] - f.box_vz_m_s;
    speed[k] = static_cast<float>(std::sqrt(u[0] * u[0] + u[1] * u[1] + w * w) / peak);
  }
  render::Image img = draw.draw(x, z, r, speed, f.box_z_m, "");
  img.texts.clear();
  render::write_png(img, tile.string());
  return img;
}

}  // namespace

render::Image montage_picture(const fs::path& dir, const SweepTable& t, const SweepPlane& p, const std::string& title) {
  const int nx = p.nx, nz = p.nz;
  const int border = 6;
  std::vector<render::Image> thumbs(p.point.size());
  {
    render::HeadlessContext ctx(render::GlBackend::Egl, kTileW, kTileH);
    for (std::size_t cell = 0; cell < p.point.size(); ++cell) {
      if (p.point[cell] < 0) continue;
      const auto& q = t.points[p.point[cell]];
      if (!q.summary) continue;  // not run, or still running: its run.h5 may be half written
      render::Image img = point_tile(ctx, dir / q.folder);
      if (img.rgb.empty()) continue;
      const int c = map_category(q);
      const render::Rgb frame = c >= 0 ? category_colours()[c].second : render::Rgb{255, 255, 255};
      for (int y = 0; y < kTileH; ++y)
        for (int xx = 0; xx < kTileW; ++xx)
          if (y < border || y >= kTileH - border || xx < border || xx >= kTileW - border) {
            unsigned char* px = &img.rgb[(static_cast<std::size_t>(y) * kTileW + xx) * 3];
            px[0] = frame.r, px[1] = frame.g, px[2] = frame.b;
          }
      thumbs[cell] = std::move(img);
    }
  }
  const double tw = 1.65, th = tw * kTileH / kTileW;  // a tile in world units; above it, its psi
  const double cw = tw + 0.1, ch = th + 0.3;
  // The picture as tall as its rows need (a line of points is one row, not a plane's height), but
  // tall enough for the key beside them.
  const int W = 2000, left = 150, bottom = 110, right = 400, top = 90, tallest = 1300;
  const double scale = std::min((W - left - right) / (nx * cw), double(tallest - bottom - top) / (nz * ch));
  const int H = std::clamp(static_cast<int>(std::ceil(nz * ch * scale)) + bottom + top, 860, tallest);
  render::HeadlessContext ctx(render::GlBackend::Egl, W, H);
  render::PlaneView view(ctx, {0, 0, nx * cw, nz * ch}, {left, bottom, W - right, H - top});
  const int font = std::max(render::kSmallestFontPx, static_cast<int>(std::min(view.px_per_m() * 0.17, 18.0)));
  std::vector<char> used(category_colours().size(), 0);
  bool any_unconverged = false, any_inferred = false;
  for (int k = 0; k < nz; ++k)
    for (int i = 0; i < nx; ++i) {
      const std::size_t cell = static_cast<std::size_t>(k) * nx + i;
      if (p.point[cell] >= 0 && t.points[p.point[cell]].failed)
        view.add_text("failed: no result", static_cast<int>(view.px_x(i * cw + 0.05 + tw / 2)), static_cast<int>(view.px_y(k * ch + th / 2)),
                      font, {20, 20, 20}, 1);
      if (p.point[cell] >= 0 && t.points[p.point[cell]].inferred) any_inferred = true;
      if (thumbs[cell].rgb.empty()) continue;
      view.add_image({i * cw + 0.05, k * ch + 0.05, i * cw + 0.05 + tw, k * ch + 0.05 + th}, thumbs[cell]);
      const auto& q = t.points[p.point[cell]];
      if (const int c = map_category(q); c >= 0) used[c] = 1;
      if (!q.has_psi()) continue;
      any_unconverged = any_unconverged || not_converged(q);
      view.add_text(psi_label(q), static_cast<int>(view.px_x(i * cw + 0.05 + tw / 2)), static_cast<int>(view.px_y(k * ch + th + 0.1)),
                    font, {20, 20, 20}, 1);
    }
  label_plane(view, t, p, cw, ch, font);
  view.add_text(title, 150, H - 50, 22, {20, 20, 20});
  std::vector<std::string> names;
  std::vector<render::Rgb> colours;
  for (std::size_t c = 0; c < used.size(); ++c)
    if (used[c]) names.push_back(category_colours()[c].first), colours.push_back(category_colours()[c].second);
  view.add_text("frame: the phase", W - 370, H - 110, 18, {20, 20, 20});
  view.add_legend(names, colours, W - 370, H - 130, 18);
  const int n = 8;  // the spheres' colour key, in bands of the sequential map
  std::vector<render::Rgb> bands;
  std::vector<std::string> edges;
  for (int b = 0; b < n; ++b) bands.push_back(render::map_colour(render::ColourMap::Sequential, (b + 0.5) / n));
  for (int e = 0; e <= n; e += 1) {
    char s[16];
    std::snprintf(s, sizeof s, e % 2 ? "" : e == n ? "≥ %g" : "%g", kTopSpeed * e / n);
    edges.push_back(s);
  }
  view.add_band_bar(bands, edges, "spheres: |v − v_box| / (A ω)", {W - 370, 200, W - 330, H / 2 - 60}, 17);
  view.add_text("each tile: the point's last frame", W - 370, 150, 16, {20, 20, 20});
  view.add_text("(the box and its travel ± A)", W - 370, 128, 16, {20, 20, 20});
  int note_y = 100;  // what the marks mean, where the montage has them
  if (any_unconverged) view.add_text("ψ*: not converged (at its maximum)", W - 370, note_y, 16, {20, 20, 20}), note_y -= 24;
  if (any_inferred) view.add_text("no tile: inferred, not run", W - 370, note_y, 16, {20, 20, 20});
  return view.render();
}

}  // namespace rheomap
