#include "maps/figures/plane_labels.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

namespace rheomap {
namespace {
render::Rgb phase_colour(Phase p) {
  switch (p) {
    case Phase::solid: return {120, 120, 120};
    case Phase::bouncing_bed: return {31, 119, 180};
    case Phase::undulations: return {23, 190, 207};
    case Phase::leidenfrost: return {214, 39, 40};
    case Phase::buoyancy_convection: return {255, 127, 14};
    case Phase::bidirectional_leidenfrost: return {148, 103, 189};
    case Phase::gas: return {188, 189, 34};
  }
  return {0, 0, 0};
}
}  // namespace

const std::vector<std::pair<std::string, render::Rgb>>& category_colours() {
  static const auto c = [] {
    std::vector<std::pair<std::string, render::Rgb>> v;
    for (Phase p : kPhases) v.emplace_back(phase_title(p), phase_colour(p));
    v.emplace_back("failed (no result)", render::Rgb{0, 0, 0});
    return v;
  }();
  return c;
}

int map_category(const SweepTable::Point& p) {
  if (p.failed) return static_cast<int>(kPhases.size());
  if (!p.phase) return -1;
  return static_cast<int>(std::find(kPhases.begin(), kPhases.end(), *p.phase) - kPhases.begin());
}

std::string psi_label(const SweepTable::Point& p) { return "ψ " + psi_value_label(p); }

std::string psi_value_label(const SweepTable::Point& p) {
  const std::string reported = p.summary ? p.summary->psi_reported() : "";
  if (!reported.empty() && reported.front() == '<') return reported;
  // Two figures at least: 3.45, 0.48, 0.50, 0.079 (two decimals would leave 0.08 one).
  char v[32], b[40];
  std::snprintf(v, sizeof v, p.psi >= 1 ? "%.2f" : "%#.2g", p.psi);
  std::snprintf(b, sizeof b, "%s%s%s", p.inferred ? "~" : "", v, !p.inferred && not_converged(p) ? "*" : "");  // ~: interpolated, not run
  return b;
}

std::string phase_words(const RunSummary& s) {
  if (!s.phase()) return "";
  return phase_title(*s.phase()) + (s.lid_contact() ? ", striking the lid" : "");
}

bool not_converged(const SweepTable::Point& p) { return p.summary && p.summary->stop_reason() == "maximum"; }

render::Rgb pale(render::Rgb c) {
  auto towards_white = [](unsigned char v) { return static_cast<unsigned char>(v + (255 - v) * 0.6); };
  return {towards_white(c.r), towards_white(c.g), towards_white(c.b)};
}

std::string axis_spacing_note(const std::vector<double>& v) {
  if (v.size() < 3) return "";
  auto even = [](const std::vector<double>& s) {  // every step within 1 % of the mean step
    const double mean = (s.back() - s.front()) / (s.size() - 1);
    for (std::size_t k = 1; k < s.size(); ++k)
      if (!(std::fabs(s[k] - s[k - 1] - mean) <= 0.01 * std::fabs(mean))) return false;
    return true;
  };
  if (even(v)) return "";
  if (std::all_of(v.begin(), v.end(), [](double x) { return x > 0; })) {
    std::vector<double> logs;
    for (double x : v) logs.push_back(std::log(x));
    if (even(logs)) return " (log scale)";
  }
  return " (points evenly spaced, not to scale)";
}

std::string axis_title(const std::string& key) {
  if (key == "drive.amplitude_m") return "A [mm]";
  if (key == "drive.frequency_hz") return "f [Hz]";
  if (key == "gamma") return "Γ = A ω² / g";
  if (key == "shaking_strength") return "S = A² ω² / (g d)";
  if (key == "container.size_m[0]") return "container length Lx [mm]";
  if (key == "container.size_m[1]") return "gap Ly [mm]";
  if (key == "container.size_m[2]") return "container height Lz [mm]";
  if (key == "particles.diameter_m") return "d [mm]";
  if (key == "particles.count") return "spheres";
  if (key == "particles.material") return "material";
  if (key == "container.wall_material") return "wall material";
  if (key == "contact.friction") return "friction μ";
  if (key == "contact.wall.friction") return "wall friction μ_w";
  if (key == "contact.restitution") return "restitution e";
  if (key == "contact.wall.restitution") return "wall restitution e_w";
  if (key == "contact.rolling_friction") return "rolling friction μ_r";
  const bool metres = key.size() > 2 && (key.ends_with("_m") || key.find("_m[") != std::string::npos);
  return metres ? key + " [mm]" : key;
}

std::string axis_value_phrase(const std::string& key, const std::string& value) {
  const std::string title = axis_title(key);
  const auto unit = title.find(" [");
  return unit == std::string::npos ? title + " = " + value
                                   : title.substr(0, unit) + " = " + value + " " + title.substr(unit + 2, title.size() - unit - 3);
}

namespace {
std::string without_unit(const std::string& title) { return title.substr(0, title.find(" [")); }
}  // namespace

std::string design_values_phrase(const SweepTable& t, const SweepTable::Point& p) {
  std::vector<std::size_t> design;
  for (std::size_t a = 0; a < t.axes.size() && a < p.values.size(); ++a)
    if (!is_drive_axis(t.axes[a].key)) design.push_back(a);
  std::string out;
  for (std::size_t a : design) {
    const std::string phrase = axis_value_phrase(t.axes[a].key, t.axes[a].text(p.values[a]));
    // One axis: its value and unit alone (the title names the axis).
    const std::string said = design.size() == 1 ? phrase.substr(phrase.find(" = ") + 3) : phrase;
    out += (out.empty() ? "" : ", ") + said;
  }
  return out;
}

std::string design_axes_name(const SweepTable& t) {
  std::string out;
  for (const auto& a : t.axes)
    if (!is_drive_axis(a.key)) out += (out.empty() ? "" : ", ") + without_unit(axis_title(a.key));
  return out;
}

namespace {
// Uneven steps spanning this factor or more are placed by their logarithm.
constexpr double kLogSpan = 4;

AxisPlacement a_cell_apart(const std::vector<double>& values, double cell) {
  AxisPlacement a{{}, axis_spacing_note(values)};
  for (std::size_t k = 0; k < values.size(); ++k) a.at.push_back((k + 0.5) * cell);
  return a;
}
}  // namespace

void label_plane(render::PlaneView& view, const SweepTable& t, const SweepPlane& p, double cw, double ch, int font,
                 double inset) {
  const AxisPlacement x = a_cell_apart(t.axes[p.ax].values, cw);
  if (p.az < 0) return label_plane(view, t, p, x, nullptr, font, inset * cw, 0);
  const AxisPlacement z = a_cell_apart(t.axes[p.az].values, ch);
  label_plane(view, t, p, x, &z, font, inset * cw, inset * ch);
}

void label_plane(render::PlaneView& view, const SweepTable& t, const SweepPlane& p, const AxisPlacement& x,
                 const AxisPlacement* z, int font, double inset_x, double inset_z) {
  const render::Rgb ink{25, 25, 25};
  const auto& ax = t.axes[p.ax];
  const double x_end = x.at.back() + x.at.front();  // the far edge: as far past the last point as the first lies in
  const int left = static_cast<int>(view.px_x(inset_x)), bottom = static_cast<int>(view.px_y(inset_z));
  // A value too near the one before it on its axis to be read beside it (points placed by value)
  // is left out; the other axis's labels are clear of it by their places.
  int last_right = std::numeric_limits<int>::min();
  for (int i = 0; i < p.nx; ++i) {
    const std::string v = ax.text(ax.values[i]);
    const int px = static_cast<int>(view.px_x(x.at[i]));
    const render::PixelRect box = render::PlaneView::estimated_box(v, px, bottom - 28, font, 1);
    if (box.left < last_right) continue;
    view.add_text(v, px, bottom - 28, font, ink, 1);
    last_right = box.right;
  }
  view.add_text(axis_title(ax.key) + x.note, static_cast<int>(view.px_x(x_end / 2)), bottom - 62, font + 2, ink, 1);
  if (!z) return;  // a row of points: no vertical axis
  const auto& az = t.axes[p.az];
  int last_top = std::numeric_limits<int>::min();
  for (int k = 0; k < p.nz; ++k) {
    const std::string v = az.text(az.values[k]);
    const int py = static_cast<int>(view.px_y(z->at[k])) - font / 2;
    const render::PixelRect box = render::PlaneView::estimated_box(v, left - 12, py, font, 2);
    if (box.bottom < last_top) continue;
    view.add_text(v, left - 12, py, font, ink, 2);
    last_top = box.top;
  }
  // Above the value column: a long title (S = ...) has no room beside the axis.
  const double z_end = z->at.back() + z->at.front();
  view.add_text(axis_title(az.key) + z->note, std::max(10, left - 120), static_cast<int>(view.px_y(z_end - inset_z)) + 12, font + 2,
                ink, 0);
}

AxisPlacement place_by_value(const std::vector<double>& v) {
  const int n = static_cast<int>(v.size());
  bool increasing = n >= 2;
  for (int k = 1; k < n; ++k) increasing = increasing && v[k] > v[k - 1];
  if (!increasing) return a_cell_apart(v, 1);
  // Even steps stay linear and even ratios logarithmic (both a cell apart, as the phase map draws
  // them); uneven ones by the logarithm where they span kLogSpan or more.
  const std::string spacing = axis_spacing_note(v);
  const bool log = spacing == " (log scale)" || (!spacing.empty() && v.front() > 0 && v.back() >= kLogSpan * v.front());
  auto u = [&](double x) { return log ? std::log(x) : x; };
  AxisPlacement a{{}, log ? " (log scale)" : ""};
  for (double x : v) a.at.push_back(0.5 + (n - 1) * (u(x) - u(v.front())) / (u(v.back()) - u(v.front())));
  return a;
}

// Fritsch and Butland (1984)'s slopes for unit spacing: the harmonic mean of the secants beside a
// centre keeps the cubic within Fritsch and Carlson (1980)'s monotone region.
double axis_value_at(const std::vector<double>& vals, double c) {
  const int n = static_cast<int>(vals.size());
  if (n < 2) return n ? vals[0] : std::nan("");  // no steps to follow
  auto secant = [&](int k) { return vals[k + 1] - vals[k]; };  // per cell: the centres are 1 apart
  auto slope = [&](int k) {  // at centre k
    if (k == 0) return secant(0);
    if (k == n - 1) return secant(n - 2);
    const double l = secant(k - 1), r = secant(k);
    return 2 / (1 / l + 1 / r);  // the harmonic mean: no overshoot between increasing values
  };
  const double u = c - 0.5;
  if (u <= 0) return vals[0] + u * slope(0);
  if (u >= n - 1) return vals[n - 1] + (u - (n - 1)) * slope(n - 1);
  const int k = std::min(static_cast<int>(u), n - 2);
  const double t = u - k, h00 = (1 + 2 * t) * (1 - t) * (1 - t), h10 = t * (1 - t) * (1 - t), h01 = t * t * (3 - 2 * t),
               h11 = t * t * (t - 1);
  return h00 * vals[k] + h10 * slope(k) + h01 * vals[k + 1] + h11 * slope(k + 1);
}
// value_at increases, so bisection finds its inverse.
double axis_cell_coordinate(const std::vector<double>& vals, double v) {
  double lo = -1, hi = static_cast<double>(vals.size()) + 1;
  for (int k = 0; k < 60; ++k) {
    const double mid = (lo + hi) / 2;
    (axis_value_at(vals, mid) < v ? lo : hi) = mid;
  }
  return (lo + hi) / 2;
}
}  // namespace rheomap
