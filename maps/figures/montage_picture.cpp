// The paper's visual method: a snapshot per point, framed in its phase's colour, psi on it, the
// points placed on the plane's grid.
#include <cstdio>

#include "maps/figures/sweep_pictures.hpp"
#include "render/headless_context.hpp"
#include "render/image.hpp"
#include "render/snapshot.hpp"
#include "sim/run_reader.hpp"

namespace rheomap {
namespace fs = std::filesystem;

namespace {

// A point's last frame, drawn from its run.h5; kept beside it as montage_tile.png so that the
// montage can be redrawn where the run files were removed to save space (a map copied home without
// them, a sweep carried between machines). The border, which shows the phase, is drawn afresh.
render::Image point_tile(render::HeadlessContext& ctx, const fs::path& point_dir, int tw, int th) {
  const fs::path run_file = point_dir / "run.h5", tile = point_dir / "montage_tile.png";
  if (!fs::exists(run_file)) {
    if (!fs::exists(tile)) return {};
    render::Image img = render::read_png(tile.string());
    return img.width == tw && img.height == th ? img : render::Image{};
  }
  const RunReader run(run_file.string());
  if (run.frames() == 0) return {};
  const Scene& sc = run.scene();
  render::SnapshotStyle st;
  st.box_width_m = sc.container.size_m.x;
  st.box_height_m = sc.container.size_m.z;
  st.travel_m = sc.drive.driven() ? sc.drive.amplitude_m : 0.0;
  render::SnapshotRenderer draw(ctx, st);
  const RunFrame f = run.frame(run.frames() - 1);
  std::vector<float> x(run.particles()), z(run.particles()), r(run.radius_m().begin(), run.radius_m().end());
  for (std::size_t k = 0; k < x.size(); ++k) x[k] = f.position[3 * k], z[k] = f.position[3 * k + 2];
  render::Image img = draw.draw(x, z, r, {}, f.box_z_m, "");
  render::write_png(img, tile.string());
  return img;
}

}  // namespace

render::Image montage_picture(const fs::path& dir, const SweepTable& t, const SweepPlane& p, const std::string& title) {
  const int nx = p.nx, nz = p.nz;
  const int tw = 320, th = 180, border = 6;
  std::vector<render::Image> thumbs(p.point.size());
  {
    render::HeadlessContext ctx(render::GlBackend::Egl, tw, th);
    for (std::size_t cell = 0; cell < p.point.size(); ++cell) {
      if (p.point[cell] < 0) continue;
      const auto& q = t.points[p.point[cell]];
      if (!q.summary) continue;  // not run, or still running: its run.h5 may be half written
      render::Image img = point_tile(ctx, dir / q.folder, tw, th);
      if (img.rgb.empty()) continue;
      const int c = map_category(q);
      const render::Rgb frame = c >= 0 ? category_colours()[c].second : render::Rgb{255, 255, 255};
      for (int y = 0; y < th; ++y)
        for (int xx = 0; xx < tw; ++xx)
          if (y < border || y >= th - border || xx < border || xx >= tw - border) {
            unsigned char* px = &img.rgb[(static_cast<std::size_t>(y) * tw + xx) * 3];
            px[0] = frame.r, px[1] = frame.g, px[2] = frame.b;
          }
      thumbs[cell] = std::move(img);
    }
  }
  const int W = 1600, H = 1000;
  render::HeadlessContext ctx(render::GlBackend::Egl, W, H);
  const double cw = 1.7, ch = 1.0;  // a thumbnail of 1.6 x 0.9 world units and its gap
  render::PlaneView view(ctx, {0, 0, nx * cw, nz * ch}, {150, 110, W - 60, H - 90});
  const int font = std::max(10, static_cast<int>(std::min(view.px_per_m() * 0.12, 18.0)));
  for (int k = 0; k < nz; ++k)
    for (int i = 0; i < nx; ++i) {
      const std::size_t cell = static_cast<std::size_t>(k) * nx + i;
      if (thumbs[cell].rgb.empty()) continue;
      view.add_image({i * cw + 0.05, k * ch + 0.05, i * cw + 1.65, k * ch + 0.95}, thumbs[cell]);
      const auto& q = t.points[p.point[cell]];
      if (!q.has_psi()) continue;
      view.add_text(psi_label(q), static_cast<int>(view.px_x(i * cw + 0.15)), static_cast<int>(view.px_y(k * ch + 0.8)), font, {20, 20, 20});
    }
  label_plane(view, t, p, cw, ch, font);
  view.add_text(title, 150, H - 50, 20, {20, 20, 20});
  return view.render();
}

}  // namespace rheomap
