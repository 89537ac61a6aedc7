// The phase map: a cell per point coloured by its phase, with lines of constant Gamma.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>

#include "maps/figures/sweep_pictures.hpp"
#include "render/headless_context.hpp"
#include "sim/drive.hpp"

namespace rheomap {
namespace {

// The cell coordinate of value v on an axis whose cell k is centred at k + 0.5: piecewise linear
// between the centres, extended past the ends by the end spacings. The axis must be increasing.
double cell_coordinate(const std::vector<double>& vals, double v) {
  const std::size_t n = vals.size();
  std::size_t k = 0;
  while (k + 2 < n && v > vals[k + 1]) ++k;
  return k + 0.5 + (v - vals[k]) / (vals[k + 1] - vals[k]);
}
// Its inverse: the value at cell coordinate c.
double value_at(const std::vector<double>& vals, double c) {
  const std::size_t n = vals.size();
  const std::size_t k = static_cast<std::size_t>(std::clamp(std::floor(c - 0.5), 0.0, static_cast<double>(n - 2)));
  return vals[k] + (c - 0.5 - k) * (vals[k + 1] - vals[k]);
}
bool increasing(const std::vector<double>& v) {
  if (v.size() < 2) return false;
  for (std::size_t k = 1; k < v.size(); ++k)
    if (!(v[k] > v[k - 1])) return false;
  return v.front() > 0;
}

// g as the runs saw it (Gamma = A w^2 / g), 9.81 when no point has run.
double gravity_of(const SweepTable& t) {
  for (const auto& q : t.points) {
    if (!q.summary) continue;
    const auto G = q.summary->gamma(), A = q.summary->amplitude_m(), f = q.summary->frequency_hz();
    if (G && *G > 0 && A && f) return drive::gravity_of(*G, *A, *f);
  }
  return 9.81;
}

// Gamma = A (2 pi f)^2 / g through the plane: A(f) = Gamma g / (2 pi f)^2, sampled up the f axis.
void add_gamma_lines(render::PlaneView& view, const SweepTable& t, const SweepPlane& p, int font) {
  const auto& a = t.axes[p.ax].values;
  const auto& f = t.axes[p.az].values;
  if (!increasing(a) || !increasing(f)) return;
  const double g = gravity_of(t);
  auto gamma = [&](double amp, double hz) { return drive::gamma(amp, hz, g); };
  const double lo = gamma(a.front(), f.front()), hi = gamma(a.back(), f.back());  // the lines the points span
  const render::Rgb ink{20, 20, 20};
  struct Placed {
    double edge;
    int left, right;
  };
  std::vector<Placed> placed;  // labels drawn so far, so that none is written over another
  for (double decade = 0.1; decade < 1e5; decade *= 10)
    for (double m : {1.0, 3.0}) {
      const double G = m * decade;
      if (G <= lo || G >= hi) continue;
      std::vector<double> xs, zs;
      for (int s = 0; s <= 400; ++s) {
        const double z = p.nz * s / 400.0, hz = value_at(f, z);
        if (hz <= 0) continue;
        const double x = cell_coordinate(a, drive::amplitude_for_gamma(G, hz, g));
        if (x >= 0 && x <= p.nx) xs.push_back(x), zs.push_back(z);
      }
      if (xs.size() < 2) continue;
      view.add_polyline(xs, zs, ink, 2);
      char b[32];
      std::snprintf(b, sizeof b, "Gamma=%g", G);
      const int width = static_cast<int>(0.6 * font * std::strlen(b)) + 10;
      // Near where the line crosses the plane's diagonal, so that the labels spread out along it, on
      // an edge between rows of cells (the cells' own text sits at their middles): the nearest edge
      // the line reaches where no other label is.
      std::size_t mid = 0;
      for (std::size_t s = 1; s < xs.size(); ++s)
        if (std::abs(xs[s] / p.nx - zs[s] / p.nz) < std::abs(xs[mid] / p.nx - zs[mid] / p.nz)) mid = s;
      std::vector<double> edges;
      for (int e = 1; e < p.nz; ++e)
        if (e >= zs.front() && e <= zs.back()) edges.push_back(e);
      std::stable_sort(edges.begin(), edges.end(),
                       [&](double u, double v) { return std::abs(u - zs[mid]) < std::abs(v - zs[mid]); });
      for (double edge : edges) {
        std::size_t at = 0;
        for (std::size_t s = 1; s < xs.size(); ++s)
          if (std::abs(zs[s] - edge) < std::abs(zs[at] - edge)) at = s;
        const int left = static_cast<int>(view.px_x(xs[at])) + 5;
        const bool free = std::none_of(placed.begin(), placed.end(), [&](const Placed& q) {
          return q.edge == edge && left < q.right && q.left < left + width;
        });
        if (!free) continue;
        view.add_text(b, left, static_cast<int>(view.px_y(edge)) - font / 2, font, ink, 0);
        placed.push_back({edge, left, left + width});
        break;
      }
    }
}
}  // namespace

render::Image phase_map_picture(const SweepTable& t, const SweepPlane& p, const std::string& title) {
  // A refined map's inferred cells take their phase's colour paled towards white: categories
  // K .. 2K-1 of the palette.
  const int K = static_cast<int>(category_colours().size());
  std::vector<int> cat(p.point.size(), -1);
  std::vector<char> used(category_colours().size(), 0);
  std::vector<render::Rgb> palette;
  for (const auto& [name, c] : category_colours()) palette.push_back(c);
  for (const auto& [name, c] : category_colours()) palette.push_back(pale(c));
  bool any_inferred = false;
  for (std::size_t c = 0; c < cat.size(); ++c)
    if (p.point[c] >= 0) {
      const SweepTable::Point& q = t.points[p.point[c]];
      cat[c] = map_category(q);
      if (cat[c] >= 0) used[cat[c]] = 1;
      if (cat[c] >= 0 && q.inferred) cat[c] += K, any_inferred = true;
    }
  std::vector<std::string> names;
  std::vector<render::Rgb> legend;
  for (std::size_t k = 0; k < used.size(); ++k)
    if (used[k]) names.push_back(category_colours()[k].first), legend.push_back(palette[k]);
  if (any_inferred) names.push_back("pale: inferred, not run"), legend.push_back(pale(render::Rgb{120, 120, 120}));
  const int W = 1280, H = 800;
  render::HeadlessContext ctx(render::GlBackend::Egl, W, H);
  render::PlaneView view(ctx, {0, 0, double(p.nx), double(p.nz)}, {150, 110, W - 330, H - 90});
  view.add_category_field({p.nx, p.nz, 0, 0, 1, 1}, cat, palette);
  view.add_rectangle({0, 0, double(p.nx), double(p.nz)}, {40, 40, 40}, 1.5);
  const int font = std::max(10, static_cast<int>(std::min(view.px_per_m() / 5, 18.0)));
  for (int k = 0; k < p.nz; ++k)
    for (int i = 0; i < p.nx; ++i) {
      const int q = p.point[static_cast<std::size_t>(k) * p.nx + i];
      if (q < 0 || !t.points[q].has_psi()) continue;
      const render::Rgb ink = t.points[q].inferred ? render::Rgb{30, 30, 30} : render::Rgb{255, 255, 255};
      view.add_text(psi_label(t.points[q]), static_cast<int>(view.px_x(i + 0.5)), static_cast<int>(view.px_y(k + 0.5)) - font / 2,
                    font, ink, 1);
    }
  if (t.axes[p.ax].key == "drive.amplitude_m" && t.axes[p.az].key == "drive.frequency_hz") add_gamma_lines(view, t, p, font - 2);
  label_plane(view, t, p, 1.0, 1.0, font);
  view.add_text(title, 150, H - 50, 20, {20, 20, 20});
  view.add_legend(names, legend, W - 300, H - 110);
  return view.render();
}

}  // namespace rheomap
