// The damping contour: filled bands of psi over the plane on a log scale (psi spans decades
// between a resting bed and a bouncing one; a narrow range on even steps), labelled iso-lines,
// phase boundaries and their names.
#include <algorithm>
#include <cmath>
#include <cstdio>

#include "maps/figures/sweep_pictures.hpp"
#include "render/headless_context.hpp"

namespace rheomap {
namespace {

constexpr double kPsiFloor = 0.005;  // run control's absolute floor: a resting bed reads "< 0.005"
constexpr int kUpsample = 15;  // nodes per cell: bands follow bilinear psi, not a triangulation

// The 1-2-5 levels from the largest at or below lo to the smallest at or above hi.
std::vector<double> log_levels(double lo, double hi) {
  std::vector<double> levels;
  for (double decade = std::pow(10.0, std::floor(std::log10(lo))); decade <= hi * 10; decade *= 10)
    for (double m : {1.0, 2.0, 5.0}) {
      const double v = m * decade;
      if (v <= lo * (1 + 1e-9)) levels.assign(1, v);
      else if (levels.empty() || levels.back() < hi * (1 - 1e-9)) levels.push_back(v);
    }
  return levels;
}

// Over a narrow range (a screening's candidates, all within a factor of a few) the 1-2-5 decades
// give one or two bands: then even steps of 1, 2 or 5 x 10^n, the largest giving at least four.
std::vector<double> even_levels(double lo, double hi) {
  const double decade = std::pow(10.0, std::floor(std::log10(hi - lo)));
  double step = decade / 10;
  for (double m : {5.0, 2.0, 1.0, 0.5, 0.2, 0.1})
    if (std::ceil(hi / (m * decade) - 1e-9) - std::floor(lo / (m * decade) + 1e-9) >= 4) {
      step = m * decade;
      break;
    }
  std::vector<double> levels;
  for (double v = std::floor(lo / step + 1e-9) * step; v < hi + step * (1 - 1e-9); v += step) levels.push_back(std::max(v, kPsiFloor));
  return levels;
}

std::string level_text(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%g", v);
  return b;
}

// A missing node (failed point) takes the mean of its finite neighbours, repeatedly: no island
// of a value no point had.
void fill_missing(std::vector<double>& v, int nx, int nz) {
  for (int pass = 0; pass < nx + nz; ++pass) {
    bool left = false;
    std::vector<double> next = v;
    for (int k = 0; k < nz; ++k)
      for (int i = 0; i < nx; ++i) {
        if (std::isfinite(v[k * nx + i])) continue;
        double sum = 0;
        int n = 0;
        for (auto [di, dk] : {std::pair{1, 0}, {-1, 0}, {0, 1}, {0, -1}}) {
          const int a = i + di, b = k + dk;
          if (a >= 0 && a < nx && b >= 0 && b < nz && std::isfinite(v[b * nx + a])) sum += v[b * nx + a], ++n;
        }
        if (n) next[k * nx + i] = sum / n;
        else left = true;
      }
    v.swap(next);
    if (!left) return;
  }
}

// The interval of increasing marks (two at least) that x lies in: i with marks[i] <= x < marks[i + 1],
// the first or the last one beyond the ends.
int interval_of(const std::vector<double>& marks, double x) {
  const auto above = std::upper_bound(marks.begin() + 1, marks.end() - 1, x);
  return static_cast<int>(above - marks.begin()) - 1;
}

// Where x (in cells) lies between the points placed at `at`: the point below it and the fraction of
// the way to the next.
std::pair<int, double> between(const std::vector<double>& at, double x) {
  const int i = interval_of(at, x);
  return {i, std::clamp((x - at[i]) / (at[i + 1] - at[i]), 0.0, 1.0)};
}

// Bilinear between the points at their places: (nx - 1) * kUpsample + 1 nodes along x, evenly
// spaced from the first point to the last.
std::vector<double> upsampled(const std::vector<double>& v, const AxisPlacement& x, const AxisPlacement& z) {
  const int nx = static_cast<int>(x.at.size()), nz = static_cast<int>(z.at.size());
  const int mx = (nx - 1) * kUpsample + 1, mz = (nz - 1) * kUpsample + 1;
  std::vector<double> out(static_cast<std::size_t>(mx) * mz);
  for (int k = 0; k < mz; ++k)
    for (int i = 0; i < mx; ++i) {
      const auto [i0, u] = between(x.at, 0.5 + double(i) / kUpsample);
      const auto [k0, w] = between(z.at, 0.5 + double(k) / kUpsample);
      out[static_cast<std::size_t>(k) * mx + i] = (1 - u) * (1 - w) * v[k0 * nx + i0] + u * (1 - w) * v[k0 * nx + i0 + 1] +
                                                  (1 - u) * w * v[(k0 + 1) * nx + i0] + u * w * v[(k0 + 1) * nx + i0 + 1];
    }
  return out;
}

// A cell's edges along an axis: the frame's ends and the midpoints between neighbouring points.
std::vector<double> cell_edges(const std::vector<double>& at) {
  std::vector<double> e{0.5};
  for (std::size_t k = 1; k < at.size(); ++k) e.push_back((at[k - 1] + at[k]) / 2);
  e.push_back(static_cast<double>(at.size()) - 0.5);
  return e;
}

// The connected regions of one category (4-neighbours): for each, its cells.
std::vector<std::vector<int>> regions(const std::vector<int>& cat, int nx, int nz) {
  std::vector<int> seen(cat.size(), 0);
  std::vector<std::vector<int>> out;
  for (int c0 = 0; c0 < nx * nz; ++c0) {
    if (seen[c0] || cat[c0] < 0) continue;
    std::vector<int> cells{c0}, stack{c0};
    seen[c0] = 1;
    while (!stack.empty()) {
      const int c = stack.back();
      stack.pop_back();
      const int i = c % nx, k = c / nx;
      for (auto [di, dk] : {std::pair{1, 0}, {-1, 0}, {0, 1}, {0, -1}}) {
        const int a = i + di, b = k + dk, n = b * nx + a;
        if (a >= 0 && a < nx && b >= 0 && b < nz && !seen[n] && cat[n] == cat[c0]) seen[n] = 1, cells.push_back(n), stack.push_back(n);
      }
    }
    out.push_back(cells);
  }
  std::sort(out.begin(), out.end(), [](const auto& u, const auto& v) { return u.size() > v.size(); });
  return out;
}
}  // namespace

render::Image damping_contour_picture(const SweepTable& t, const SweepPlane& p, const std::string& title) {
  const int nx = p.nx, nz = p.nz;
  if (nx < 2 || nz < 2) return {};  // contours need a plane
  std::vector<double> psi(p.point.size(), std::nan(""));
  std::vector<int> cat(p.point.size(), -1);
  for (std::size_t c = 0; c < psi.size(); ++c)
    if (p.point[c] >= 0) psi[c] = t.points[p.point[c]].psi, cat[c] = map_category(t.points[p.point[c]]);
  // Levels from every point of the sweep (the planes of a parameter study share one colour scale)
  // where the bed moves: a resting bed's psi is a bound, drawn in its own grey, not a band (the
  // moving beds' bands would otherwise reach down to it, a band like any other).
  const int solid = static_cast<int>(std::find(kPhases.begin(), kPhases.end(), Phase::solid) - kPhases.begin());
  double lo = 1e300, hi = -1e300;
  for (const bool moving_only : {true, false}) {  // only resting beds: the bound's own scale
    for (const auto& q : t.points)
      if (q.has_psi() && !(moving_only && map_category(q) == solid))
        lo = std::min(lo, std::max(q.psi, kPsiFloor)), hi = std::max(hi, std::max(q.psi, kPsiFloor));
    if (hi > lo) break;
  }
  if (!(hi > lo)) return {};
  const bool log_scale = log_levels(lo, hi).size() >= 4;
  const std::vector<double> levels = log_scale ? log_levels(lo, hi) : even_levels(lo, hi);
  std::vector<double> log_psi(psi.size());
  for (std::size_t c = 0; c < psi.size(); ++c)
    log_psi[c] = std::isfinite(psi[c]) ? std::log10(std::max(psi[c], levels.front())) : std::nan("");
  std::vector<double> log_levels_;
  for (double l : levels) log_levels_.push_back(std::log10(l));
  const int W = 1280, H = 800, key_left = W - 300;  // the key's column: the band bar and the notes
  render::HeadlessContext ctx(render::GlBackend::Egl, W, H);
  render::PlaneView view(ctx, {0, 0, double(nx), double(nz)}, {150, 110, W - 330, H - 90});
  const render::PlaneGrid nodes{(nx - 1) * kUpsample + 1, (nz - 1) * kUpsample + 1, 0.5, 0.5, 1.0 / kUpsample, 1.0 / kUpsample};
  // The points placed by value (a band between uneven points drawn to scale), each cell (i, k)
  // spanning [ex[i], ex[i + 1]] x [ez[k], ez[k + 1]] around its point.
  const AxisPlacement xa = place_by_value(t.axes[p.ax].values), za = place_by_value(t.axes[p.az].values);
  const std::vector<double> ex = cell_edges(xa.at), ez = cell_edges(za.at);
  // A resting bed's psi is a bound, and its boundary a phase transition: the moving beds' bands are
  // interpolated among themselves (none pulled towards the bound) and the resting cells drawn grey.
  std::vector<double> moving = log_psi;
  bool any_solid = false;
  for (std::size_t c = 0; c < moving.size(); ++c)
    if (cat[c] == solid) moving[c] = std::nan(""), any_solid = true;
  fill_missing(moving, nx, nz);  // a cell without psi (failed) filled from the moving beds beside it
  fill_missing(log_psi, nx, nz);
  // The bands run on under the resting beds' grey: their own value there would squeeze every band
  // between it and their neighbours' into the node spacing astride the boundary, a fringe.
  const std::vector<double> lines = upsampled(any_solid && std::isfinite(moving.front()) ? moving : log_psi, xa, za);
  std::vector<char> resting(lines.size(), 0);  // the nodes inside a resting bed's cell: no iso-line there
  const int mx = (nx - 1) * kUpsample + 1;
  for (std::size_t n = 0; any_solid && n < lines.size(); ++n) {
    const int i = interval_of(ex, 0.5 + double(n % mx) / kUpsample), k = interval_of(ez, 0.5 + double(n / mx) / kUpsample);
    resting[n] = cat[static_cast<std::size_t>(k) * nx + i] == solid;
  }
  view.add_filled_contours(nodes, lines, log_levels_, render::ColourMap::Sequential);
  // Phase boundaries: the edges between cells of different phases, inside the nodes' extent
  // [0.5, n - 0.5], where the bands end: beyond it the paper is bare.
  const double x0 = ex.front(), x1 = ex.back(), z0 = ez.front(), z1 = ez.back();
  // The resting beds' cells in their grey (the phase map's), edge to edge (no band's rim round them).
  const render::Rgb resting_grey = category_colours()[solid].second;
  for (int k = 0; k < nz; ++k)
    for (int i = 0; i < nx; ++i)
      if (cat[static_cast<std::size_t>(k) * nx + i] == solid) view.add_filled_rectangle({ex[i], ez[k], ex[i + 1], ez[k + 1]}, resting_grey, 1);
  bool boundaries = false;  // the title's key names them only where some are drawn
  for (int k = 0; k < nz; ++k)
    for (int i = 0; i < nx; ++i) {
      const int c = cat[static_cast<std::size_t>(k) * nx + i];
      if (i + 1 < nx && cat[static_cast<std::size_t>(k) * nx + i + 1] != c)
        view.add_polyline({ex[i + 1], ex[i + 1]}, {ez[k], ez[k + 1]}, {255, 255, 255}, 4), boundaries = true;
      if (k + 1 < nz && cat[static_cast<std::size_t>(k + 1) * nx + i] != c)
        view.add_polyline({ex[i], ex[i + 1]}, {ez[k + 1], ez[k + 1]}, {255, 255, 255}, 4), boundaries = true;
    }
  view.add_rectangle({x0, z0, x1, z1}, {40, 40, 40}, 1.5);
  label_plane(view, t, p, xa, &za, 16, 0.5, 0.5);  // first: the labels placed below keep clear of these
  const int font = 14;
  // A failed point has no psi: its cell is blanked, not filled from its neighbours, and says so.
  const int failed = static_cast<int>(category_colours().size()) - 1;
  for (int k = 0; k < nz; ++k)
    for (int i = 0; i < nx; ++i)
      if (cat[static_cast<std::size_t>(k) * nx + i] == failed) {
        const render::Rgb black = category_colours().back().second;  // failed, as on the phase map
        view.add_filled_rectangle({ex[i], ez[k], ex[i + 1], ez[k + 1]}, black, 1);
        view.add_text("failed", static_cast<int>(view.px_x((ex[i] + ex[i + 1]) / 2)), static_cast<int>(view.px_y((ez[k] + ez[k + 1]) / 2)) - 6,
                      12, {255, 255, 255}, 1);
      }
  // Each region's phase named at its innermost cell, largest regions first, else (a region of the
  // last column) beside the frame; a name that would cover another is left to the phase map's legend.
  for (const auto& cells : regions(cat, nx, nz)) {
    if (cat[cells.front()] == failed) continue;  // named in its cells
    std::vector<std::pair<int, int>> inner;  // (same-region neighbours, cell): the innermost first
    for (int c : cells) {
      int same = 0;
      for (int d : cells) same += std::abs(d % nx - c % nx) <= 1 && std::abs(d / nx - c / nx) <= 1;
      inner.push_back({-same, c});
    }
    std::sort(inner.begin(), inner.end());
    const std::string full = category_colours()[cat[cells.front()]].first;
    const std::string name = full.substr(0, full.find(" ("));  // "solid", where the legend says more
    bool named = false;
    for (const auto& [same, c] : inner) {
      const int i = c % nx, k = c / nx;  // at the middle of the cell's part inside the frame
      const double cx = (ex[i] + ex[i + 1]) / 2, cz = (ez[k] + ez[k + 1]) / 2;
      const int x = static_cast<int>(view.px_x(cx)), y = static_cast<int>(view.px_y(cz)) - font / 2;
      const render::PixelRect box = render::PlaneView::estimated_box(name, x, y, font, 1);
      if (!view.clear_of_text(box) || box.left < view.px_x(x0) || box.right > view.px_x(x1)) continue;
      view.add_text(name, x, y, font, {20, 20, 20}, 1, render::Rgb{255, 255, 255});
      named = true;
      break;
    }
    // A region too small for its name inside the frame (a corner's quarter cell) is named right of
    // the frame at its height, a leader from its middle to the name.
    for (int c : cells) {
      if (named || c % nx != nx - 1) continue;
      const double cz = (ez[c / nx] + ez[c / nx + 1]) / 2, cx = (ex[nx - 1] + x1) / 2;
      const int x = static_cast<int>(view.px_x(x1)) + 14, y = static_cast<int>(view.px_y(cz)) - font / 2;
      const render::PixelRect box = render::PlaneView::estimated_box(name, x, y, font, 0);
      // Clear of the band bar and notes drawn later, by the name's measured width (the estimate runs long).
      if (!view.clear_of_text(box) || x + render::PlaneView::text_width_px(name, font) >= key_left) continue;
      view.add_polyline({cx, x1 + 10 / view.px_per_m()}, {cz, cz}, {20, 20, 20}, 1.5);
      view.add_text(name, x, y, font, {20, 20, 20}, 0);
      named = true;
    }
  }
  // Iso-lines at the inner levels, each labelled where it is free of the names.
  const std::vector<double> inner(log_levels_.begin() + 1, log_levels_.end() - 1);
  std::vector<std::string> inner_labels;
  for (std::size_t l = 1; l + 1 < levels.size(); ++l) inner_labels.push_back(level_text(levels[l]));
  view.add_iso_lines(nodes, lines, inner, inner_labels, {20, 20, 20}, font, resting);
  if (t.refined) {  // a refined map's bands are interpolated between the points it ran: mark them
    for (int k = 0; k < nz; ++k)
      for (int i = 0; i < nx; ++i)
        if (const int q = p.point[static_cast<std::size_t>(k) * nx + i]; q >= 0 && t.points[q].summary)
          view.add_filled_rectangle({xa.at[i] - 0.03, za.at[k] - 0.03, xa.at[i] + 0.03, za.at[k] + 0.03}, {20, 20, 20}, 2);  // over the grey
    view.add_text("dots: the points run (refined map)", key_left, 95, font, {20, 20, 20}, 0);
  }
  // The points' typical uncertainty beside the bands: a band finer than it is noise, not design.
  std::vector<double> relative, absolute;
  for (int q : p.point)
    if (q >= 0 && t.points[q].summary && t.points[q].psi > 0)
      if (const auto hw = t.points[q].summary->psi_half_width())
        relative.push_back(*hw / t.points[q].psi), absolute.push_back(*hw);
  if (!relative.empty()) {
    const auto median = [](std::vector<double> v) {
      std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end());
      return v[v.size() / 2];
    };
    char b[64];
    std::snprintf(b, sizeof b, "95 %% intervals: ±%.2g %% of ψ (median)", 100 * median(relative));
    view.add_text(b, key_left, 120, font, {20, 20, 20}, 0);
    if (!log_scale && median(absolute) > levels[1] - levels[0])  // an even step finer than the points are known
      view.add_text("wider than a band: the bands\ndo not tell the points apart", key_left, 100 - font, font, {214, 39, 40}, 0);
  }
  std::vector<render::Rgb> bands;
  std::vector<std::string> edges;
  const int n = static_cast<int>(levels.size()) - 1;
  for (int b = 0; b < n; ++b) bands.push_back(render::map_colour(render::ColourMap::Sequential, (b + 0.5) / n));
  for (double l : levels) edges.push_back(level_text(l));
  if (lo <= kPsiFloor) edges.front() = "≤ " + edges.front();  // a moving bed's psi below the floor, drawn at it
  const std::string scale = log_scale ? " (log scale)" : " (linear scale)";
  view.add_band_bar(bands, edges, "ψ" + scale, {key_left + 10, 190, key_left + 50, H - 160}, 15);
  if (any_solid) {  // what the grey holds: the resting beds' bound, or the largest psi measured on one
    double measured = 0, bound = 0;
    for (int q : p.point) {
      if (q < 0 || map_category(t.points[q]) != solid || !t.points[q].has_psi()) continue;
      const auto upper = t.points[q].summary ? t.points[q].summary->psi_upper_bound() : std::nullopt;
      if (upper) bound = std::max(bound, *upper);
      else measured = std::max(measured, t.points[q].psi);
    }
    char key[64];
    if (measured > bound || !(bound > 0)) std::snprintf(key, sizeof key, "solid: ψ ≤ %.2g", measured);
    else std::snprintf(key, sizeof key, "solid (resting): ψ < %g", bound);
    view.add_legend({key}, {resting_grey}, key_left + 10, 172, 15);
  }
  const render::PlaneView::FittedTitle fitted = render::PlaneView::fitted_title(
      title + scale + (boundaries ? "; white lines: phase boundaries" : "; one phase throughout"), 150, W, 20);
  view.add_text(fitted.text, 150, H - 50 - (fitted.lines - 1) * 24, 20, {20, 20, 20});
  return view.render();
}

}  // namespace rheomap
