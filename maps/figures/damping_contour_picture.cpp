// The damping contour: filled bands of psi over the plane, labelled iso-lines, phase boundaries.
#include <algorithm>
#include <cmath>

#include "maps/figures/sweep_pictures.hpp"
#include "render/headless_context.hpp"

namespace rheomap {

render::Image damping_contour_picture(const SweepTable& t, const SweepPlane& p, const std::string& title) {
  const int nx = p.nx, nz = p.nz;
  if (nx < 2 || nz < 2) return {};  // contours need a plane
  std::vector<double> psi(p.point.size(), std::nan(""));
  std::vector<int> cat(p.point.size(), -1);
  for (std::size_t c = 0; c < psi.size(); ++c)
    if (p.point[c] >= 0) psi[c] = t.points[p.point[c]].psi, cat[c] = map_category(t.points[p.point[c]]);
  // Levels from every point of the sweep: the planes of a parameter study share one colour scale.
  double lo = 1e300, hi = -1e300, mean = 0;
  int n = 0;
  for (const auto& q : t.points)
    if (q.has_psi()) lo = std::min(lo, q.psi), hi = std::max(hi, q.psi);
  for (double v : psi)
    if (std::isfinite(v)) mean += v, ++n;
  if (!(hi > lo) || n == 0) return {};
  // Levels in round steps, about 8 bands.
  const double raw = (hi - lo) / 8, p10 = std::pow(10.0, std::floor(std::log10(raw)));
  const double step = raw / p10 <= 1 ? p10 : raw / p10 <= 2 ? 2 * p10 : raw / p10 <= 5 ? 5 * p10 : 10 * p10;
  std::vector<double> levels;
  for (double l = std::floor(lo / step) * step; l <= hi + step * 1e-9; l += step) levels.push_back(l);
  levels.push_back(levels.back() + step);
  for (double& v : psi)
    if (!std::isfinite(v)) v = mean / n;  // contours need every node: a missing point takes the mean
  const int W = 1280, H = 800;
  render::HeadlessContext ctx(render::GlBackend::Egl, W, H);
  render::PlaneView view(ctx, {0, 0, double(nx), double(nz)}, {150, 110, W - 330, H - 90});
  const render::PlaneGrid nodes{nx, nz, 0.5, 0.5, 1, 1};
  view.add_filled_contours(nodes, psi, levels, render::ColourMap::Sequential);
  const std::vector<double> inner(levels.begin() + 1, levels.end() - 1);
  const int font = std::max(10, static_cast<int>(std::min(view.px_per_m() / 6, 16.0)));
  view.add_iso_lines(nodes, psi, inner, {20, 20, 20}, font);
  // Phase boundaries: the edges between cells of different phases (cells [i, i+1] x [k, k+1]), cut
  // to the nodes' extent [0.5, n - 0.5], where the bands end: beyond it the paper is bare.
  const double x0 = 0.5, x1 = nx - 0.5, z0 = 0.5, z1 = nz - 0.5;
  auto cut = [](double v, double lo, double hi) { return std::clamp(v, lo, hi); };
  for (int k = 0; k < nz; ++k)
    for (int i = 0; i < nx; ++i) {
      const int c = cat[static_cast<std::size_t>(k) * nx + i];
      if (i + 1 < nx && cat[static_cast<std::size_t>(k) * nx + i + 1] != c)
        view.add_polyline({i + 1.0, i + 1.0}, {cut(k, z0, z1), cut(k + 1.0, z0, z1)}, {255, 255, 255}, 5);
      if (k + 1 < nz && cat[static_cast<std::size_t>(k + 1) * nx + i] != c)
        view.add_polyline({cut(i, x0, x1), cut(i + 1.0, x0, x1)}, {k + 1.0, k + 1.0}, {255, 255, 255}, 5);
    }
  view.add_rectangle({x0, z0, x1, z1}, {40, 40, 40}, 1.5);
  if (t.refined) {  // a refined map's bands are interpolated between the points it ran: mark them
    for (int k = 0; k < nz; ++k)
      for (int i = 0; i < nx; ++i)
        if (const int q = p.point[static_cast<std::size_t>(k) * nx + i]; q >= 0 && t.points[q].summary)
          view.add_filled_rectangle({i + 0.47, k + 0.47, i + 0.53, k + 0.53}, {20, 20, 20});
    view.add_text("dots: the points run (refined map)", W - 300, 120, font, {20, 20, 20}, 0);
  }
  label_plane(view, t, p, 1.0, 1.0, font, 0.5);
  view.add_colour_bar(render::ColourMap::Sequential, levels.front(), levels.back(), "psi [-]", {W - 300, 160, W - 220, H - 140});
  view.add_text(title, 150, H - 50, 20, {20, 20, 20});
  return view.render();
}

}  // namespace rheomap
