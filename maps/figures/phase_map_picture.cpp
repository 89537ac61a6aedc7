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

// Gamma = A (2 pi f)^2 / g through the plane: A(f) = Gamma g / (2 pi f)^2, sampled up the f axis,
// each labelled outside the frame where it leaves it (right, else top), where no cell's text is.
void add_gamma_lines(render::PlaneView& view, const SweepTable& t, const SweepPlane& p, int font) {
  const auto& a = t.axes[p.ax].values;
  const auto& f = t.axes[p.az].values;
  if (!increasing(a) || !increasing(f)) return;
  const double g = gravity_of(t);
  auto gamma = [&](double amp, double hz) { return drive::gamma(amp, hz, g); };
  const double lo = gamma(a.front(), f.front()), hi = gamma(a.back(), f.back());  // the lines the points span
  const render::Rgb ink{20, 20, 20};
  for (double decade = 0.1; decade < 1e5; decade *= 10)
    for (double m : {1.0, 3.0}) {
      const double G = m * decade;
      if (G <= lo || G >= hi) continue;
      std::vector<double> xs, zs;
      for (int s = 0; s <= 400; ++s) {
        const double z = p.nz * s / 400.0, hz = axis_value_at(f, z);
        if (hz <= 0) continue;
        const double x = axis_cell_coordinate(a, drive::amplitude_for_gamma(G, hz, g));
        if (x >= 0 && x <= p.nx) xs.push_back(x), zs.push_back(z);
      }
      if (xs.size() < 2) continue;
      view.add_polyline(xs, zs, ink, 1.5);
      char b[32];
      std::snprintf(b, sizeof b, "Γ = %g", G);
      // xs falls as zs rises: the line comes in at the right edge (or the bottom) and leaves at the
      // top (or the left edge); labelled outside the frame where that is clear of other text.
      const int right = static_cast<int>(view.px_x(p.nx)) + 6;
      const int in_y = static_cast<int>(view.px_y(zs.front())) - font / 2;
      const int top_x = static_cast<int>(view.px_x(xs.back())), top_y = static_cast<int>(view.px_y(p.nz)) + 6;
      const int left_x = static_cast<int>(view.px_x(0)) - 8, left_y = static_cast<int>(view.px_y(zs.back())) - font / 2;
      if (zs.front() > 0.01 && view.clear_of_text(render::PlaneView::estimated_box(b, right, in_y, font, 0)))
        view.add_text(b, right, in_y, font, ink, 0);
      else if (zs.back() >= p.nz - 0.01 && view.clear_of_text(render::PlaneView::estimated_box(b, top_x, top_y, font, 1)))
        view.add_text(b, top_x, top_y, font, ink, 1);
      else if (zs.back() < p.nz - 0.01 && view.clear_of_text(render::PlaneView::estimated_box(b, left_x, left_y, font, 2)))
        view.add_text(b, left_x, left_y, font, ink, 2);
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
  bool any_inferred = false, any_multistable = false, any_unconverged = false;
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
  const int W = 1280, H = 800;
  render::HeadlessContext ctx(render::GlBackend::Egl, W, H);
  render::PlaneView view(ctx, {0, 0, double(p.nx), double(p.nz)}, {150, 110, W - 390, H - 90});
  view.add_category_field({p.nx, p.nz, 0, 0, 1, 1}, cat, palette);
  view.add_rectangle({0, 0, double(p.nx), double(p.nz)}, {40, 40, 40}, 1.5);
  // Each cell's psi on a box of its own colour (the Gamma lines pass behind it), its 95 %
  // half-width under it; a multistable point framed in white.
  const int font = std::max(render::kSmallestFontPx, static_cast<int>(std::min(view.px_per_m() / 4, 18.0)));
  const int small = std::max(render::kSmallestFontPx, font - 4);
  for (int k = 0; k < p.nz; ++k)
    for (int i = 0; i < p.nx; ++i) {
      const std::size_t c = static_cast<std::size_t>(k) * p.nx + i;
      const int q = p.point[c];
      if (q < 0 || !t.points[q].has_psi()) continue;
      const SweepTable::Point& pt = t.points[q];
      const render::Rgb ink = pt.inferred ? render::Rgb{30, 30, 30} : render::Rgb{255, 255, 255};
      const render::Rgb box = cat[c] >= 0 ? palette[cat[c]] : render::Rgb{255, 255, 255};
      const std::string value = psi_value_label(pt);
      // A bound ("< 0.005") is the whole statement: no interval beside it.
      const double hw_or_0 = pt.summary && value.front() != '<' ? pt.summary->psi_half_width().value_or(-1.0) : -1.0;
      const std::optional<double> hw = hw_or_0 >= 0 ? std::optional<double>(hw_or_0) : std::nullopt;
      const int x = static_cast<int>(view.px_x(i + 0.5)), y = static_cast<int>(view.px_y(k + 0.5));
      any_unconverged = any_unconverged || not_converged(pt);
      const int size = value.size() > 5 ? small : font;  // "< 0.005" in the cell's width
      view.add_text(value, x, hw ? y + 1 : y - size / 2, size, ink, 1, box);
      if (hw) {
        char b[32];
        if (*hw < 0.001) std::snprintf(b, sizeof b, "±<0.001");
        else std::snprintf(b, sizeof b, "±%.2g", *hw);  // two figures: 1.6 is not "2"
        view.add_text(b, x, y - small - 3, small, ink, 1, box);
      }
      if (pt.replicas && pt.replicas->multistable()) {
        view.add_rectangle({i + 0.06, k + 0.06, i + 0.94, k + 0.94}, {255, 255, 255}, 3);
        any_multistable = true;
      }
    }
  label_plane(view, t, p, 1.0, 1.0, font);
  if (t.axes[p.ax].key == "drive.amplitude_m" && t.axes[p.az].key == "drive.frequency_hz") add_gamma_lines(view, t, p, 14);
  view.add_text(title, 150, H - 50, 20, {20, 20, 20});
  view.add_legend(names, legend, W - 300, H - 110);
  const int below = H - 110 - static_cast<int>(names.size() + 1) * (H / 40 + H / 80) - 20;
  view.add_text("ψ: specific damping capacity,", W - 300, below, 14, {25, 25, 25});
  view.add_text("± its 95 % interval (one run;", W - 300, below - 20, 14, {25, 25, 25});
  view.add_text("none: too few steady cycles)", W - 300, below - 40, 14, {25, 25, 25});
  int note = below - 64;
  if (any_multistable) view.add_text("white frame: two states found", W - 300, note, 14, {25, 25, 25}), note -= 20;
  if (any_inferred) {  // pale in its phase's colour, not a swatch of its own: said, not keyed
    view.add_text("pale cell, ~ψ: inferred from the", W - 300, note, 14, {25, 25, 25});
    view.add_text("   points run round it, not run", W - 300, note - 20, 14, {25, 25, 25});
    note -= 44;
  }
  if (any_unconverged) {
    view.add_text("*: stopped at the maximum cycles,", W - 300, note, 14, {25, 25, 25});
    view.add_text("   ψ not known to the tolerance", W - 300, note - 20, 14, {25, 25, 25});
  }
  return view.render();
}

}  // namespace rheomap
