// The damping charts engineers read a damper by: psi against Gamma for every point, coloured by
// phase, and psi against f at each A (the damping curves); each psi with its 95 % interval, a
// resting bed's bound drawn down to the axis.
#include <algorithm>
#include <cstdio>
#include <limits>
#include <utility>

#include "maps/figures/sweep_pictures.hpp"
#include "render/chart.hpp"
#include "render/colour_map.hpp"
#include "render/headless_context.hpp"

namespace rheomap {
namespace {

// A point's psi into a series: the value, and its interval (or, for a bound, the bar below it,
// its mark a triangle pointing down); a point not converged drawn as an open square.
void add_point(render::PointSeries& s, double x, const SweepTable::Point& q) {
  const auto bound = q.summary ? q.summary->psi_upper_bound() : std::nullopt;
  const double hw = q.summary ? q.summary->psi_half_width().value_or(0.0) : 0.0;  // none: no bar
  s.x.push_back(x), s.y.push_back(bound ? *bound : q.psi);
  s.y_lo.push_back(bound ? 0.0 : q.psi - hw);
  s.y_hi.push_back(bound ? *bound : q.psi + hw);
  s.open.push_back(not_converged(q));
  s.bound.push_back(bound.has_value());
}

// The series that have points, and a key to the marks drawn: the bar, and where any are drawn, the
// bound's triangle and the open square.
std::vector<render::PointSeries> drawn(std::vector<render::PointSeries> series) {
  std::vector<render::PointSeries> d;
  bool open = false, bound = false, to_zero = false;
  for (auto& s : series) {
    for (std::size_t k = 0; k < s.open.size(); ++k) open = open || (s.open[k] && !(k < s.bound.size() && s.bound[k]));  // a bound is drawn ▼ only
    bound = bound || std::find(s.bound.begin(), s.bound.end(), 1) != s.bound.end();
    for (std::size_t k = 0; k < s.y_lo.size(); ++k) to_zero = to_zero || (!(k < s.bound.size() && s.bound[k]) && s.y_hi[k] > 0 && !(s.y_lo[k] > 0));
    if (!s.x.empty()) d.push_back(std::move(s));
  }
  if (d.empty()) return d;  // nothing to draw, and so no key
  // The marks' key, listed by glyphs (entries with no point of their own). A log axis has no 0: a
  // bound's bar, and an interval reaching 0, are drawn down to the axis.
  d.push_back(render::PointSeries::key("I", "bar: 95 % interval"));
  if (to_zero) d.push_back(render::PointSeries::key(" ", "(to the axis: reaching 0)"));
  if (bound) d.push_back(render::PointSeries::key("▼", "a bound: ψ lies below it"));
  if (open) d.push_back(render::PointSeries::key("□", "not converged"));
  return d;
}

}  // namespace

render::Image damping_vs_gamma_picture(const SweepTable& t, const std::string& at) {
  std::vector<render::PointSeries> by_phase;
  for (const auto& [name, colour] : category_colours()) by_phase.push_back(render::PointSeries::named(name, colour, false));
  for (const auto& q : t.points) {
    const int c = map_category(q);
    const auto gamma = q.summary ? q.summary->gamma() : std::nullopt;
    if (c < 0 || q.inferred || !q.has_psi() || !gamma) continue;
    add_point(by_phase[c], *gamma, q);
    // A design or study axis is not on the chart: each point named by its value there.
    if (const std::string named = design_values_phrase(t, q); !named.empty()) by_phase[c].labels.push_back(named);
  }
  const auto series = drawn(std::move(by_phase));
  // At one Gamma (a screening of design keys) every point lies on one vertical line: the ranking says more.
  double g_lo = 1e300, g_hi = -1e300;
  for (const auto& s : series)
    for (double g : s.x) g_lo = std::min(g_lo, g), g_hi = std::max(g_hi, g);
  if (series.empty() || !(g_hi > g_lo * (1 + 1e-6))) return {};
  render::HeadlessContext ctx(render::GlBackend::Egl, 1280, 800);
  const std::string named = design_axes_name(t);
  // A colon after the point's context: where the title is too long, it breaks there.
  return render::draw_log_log(ctx, "ψ against Γ" + at + ": every point run, by phase" + (named.empty() ? "" : ", labelled by " + named),
                              "Γ = A ω² / g", "ψ [-]", series);
}

render::Image damping_curves_picture(const SweepTable& t, const SweepPlane& p, const std::string& at) {
  if (t.axes[p.ax].key != "drive.amplitude_m" || t.axes[p.az].key != "drive.frequency_hz") return {};
  std::vector<render::PointSeries> curves;
  const int na = p.nx;
  for (int i = 0; i < na; ++i) {
    // Amplitude is ordered, so its colours are too (the sequential map: dark small, light large),
    // and none is mistaken for a phase's colour in the chart beside it.
    const double shade = na > 1 ? 0.9 * i / (na - 1) : 0.0;
    const std::string mm = t.axes[p.ax].text(t.axes[p.ax].values[i]);
    auto s = render::PointSeries::named("A = " + mm + " mm", render::map_colour(render::ColourMap::Sequential, shade));
    s.end_label = mm;  // ten curves of one hue family are told apart by their names at their ends
    for (int k = 0; k < p.nz; ++k) {
      const int q = p.point[static_cast<std::size_t>(k) * p.nx + i];
      if (q >= 0 && t.points[q].inferred) {  // inferred, not run: the curve broken there, not bridged
        const double nan = std::numeric_limits<double>::quiet_NaN();
        s.x.push_back(t.axes[p.az].values[k]), s.y.push_back(nan), s.y_lo.push_back(nan), s.y_hi.push_back(nan), s.open.push_back(0), s.bound.push_back(0);
        continue;
      }
      if (q < 0 || !t.points[q].has_psi()) continue;
      add_point(s, t.axes[p.az].values[k], t.points[q]);
    }
    curves.push_back(std::move(s));
  }
  const auto series = drawn(std::move(curves));
  if (series.empty()) return {};
  // Every point of the sweep, so that the panels of a study (one per gap) share one range.
  double lo = 0, hi = 0;
  for (const auto& q : t.points) {
    if (q.inferred || !q.has_psi()) continue;
    auto s = render::PointSeries::named("", {0, 0, 0});
    add_point(s, 1.0, q);
    for (double v : {s.y_lo[0], s.y_hi[0], s.y[0]})
      if (v > 0) lo = lo > 0 ? std::min(lo, v) : v, hi = std::max(hi, v);
  }
  render::HeadlessContext ctx(render::GlBackend::Egl, 1280, 800);
  return render::draw_log_log(ctx, "Damping curves" + at + ": ψ against f at each A (A in mm at each curve's end)", "f [Hz]",
                              "ψ [-]", series, {}, {lo, hi}, t.axes[p.az].values);  // ticked at the swept frequencies
}

render::Image ranking_picture(const SweepTable& t, const std::string& at) {
  std::vector<render::RankedEntry> rows;
  std::vector<char> used(category_colours().size(), 0);
  for (int q : t.ranked_by_psi()) {
    const SweepTable::Point& p = t.points[q];
    std::string label;
    for (std::size_t a = 0; a < t.axes.size(); ++a)  // "d = 2.2 mm", "spheres = 2000"
      label += (a ? ", " : "") + axis_value_phrase(t.axes[a].key, t.axes[a].text(p.values[a]));
    const double hw = p.summary ? p.summary->psi_half_width().value_or(0.0) : 0.0;  // none: no bar
    const int c = map_category(p);
    if (c >= 0) used[c] = 1;
    rows.push_back({label, p.psi, p.psi - hw, p.psi + hw,
                    c >= 0 ? category_colours()[c].second : render::Rgb{0, 0, 0}});
  }
  if (rows.empty()) return {};
  std::vector<std::string> names;
  std::vector<render::Rgb> colours;
  for (std::size_t c = 0; c < used.size(); ++c)
    if (used[c]) names.push_back(category_colours()[c].first), colours.push_back(category_colours()[c].second);
  const int H = std::max(500, 160 + 34 * static_cast<int>(rows.size()));
  render::HeadlessContext ctx(render::GlBackend::Egl, 1280, H);
  return render::draw_ranking(ctx,
                              "Candidates ranked by ψ" + at +
                                  ": bars 95 % intervals (overlapping: not told apart; no bar: too few stationary cycles)",
                              "ψ [-], specific damping capacity", rows, names, colours);
}

}  // namespace rheomap
