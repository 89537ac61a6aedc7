#include "render/chart.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <initializer_list>

#include "render/round_numbers.hpp"

namespace rheomap::render {
namespace {
constexpr double kHeight = 1.0;  // the chart's own world units: the width follows the plot's aspect

// The world width that fills `plot` at kHeight (PlaneView keeps the world's aspect).
double world_width(const PixelRect& plot) { return kHeight * (plot.right - plot.left) / double(plot.top - plot.bottom); }

// A range covering [lo, hi] in whole steps of 1, 2 or 5 x 10^n, with about 5 intervals. An end
// within a thousandth of a step past a tick stops at it (a run's last sample a step past its last
// cycle, a force of -1e-6 M g): a whole step more of axis for less than a pixel of line.
void nice_range(double& lo, double& hi, int& labels) {
  constexpr double kPastATick = 1e-3;
  const double step = one_two_five_at_least((hi - lo) / 5);
  lo = std::floor(lo / step + kPastATick) * step;
  hi = std::ceil(hi / step - kPastATick) * step;
  labels = static_cast<int>(std::lround((hi - lo) / step)) + 1;
}

struct Frame {
  std::unique_ptr<PlaneView> view;
  double x_lo, x_hi, y_lo, y_hi;
  double width;  // the world's, kHeight high
  double wx(double x) const { return (x - x_lo) / (x_hi - x_lo) * width; }
  double wy(double y) const { return (y - y_lo) / (y_hi - y_lo) * kHeight; }
};

// Where a chart's parts go in a picture of W x H: the axes with room left for the tick labels and
// the y title, right for the legend's widest entry, and the title above, broken after its first
// colon onto a second line (the axes lowered for it) where one line would leave the picture.
struct ChartLayout {
  PixelRect plot;
  std::string title;
  int title_y = 0, title_font = 0;
};

ChartLayout chart_layout(int W, int H, const std::string& title, const std::vector<std::string>& legend) {
  ChartLayout c;
  const int legend_font = std::max(kSmallestFontPx, H / 52);
  int widest = 0;
  for (const auto& l : legend) widest = std::max(widest, PlaneView::text_width_px(l, legend_font));
  const int swatch = legend_font + 4, legend_room = 30 + swatch + swatch / 2 + widest + 20;
  c.plot = {std::max(100, W / 7), std::max(60, H / 7), W - std::max(W / 4, legend_room), H - std::max(50, H / 9)};
  c.title_font = std::max(kSmallestFontPx, H / 36);
  const PlaneView::FittedTitle fitted = PlaneView::fitted_title(title, c.plot.left, W, c.title_font);
  c.title = fitted.text;
  c.title_y = H - std::max(30, H / 16);
  if (fitted.lines == 2) {
    const int line = static_cast<int>(1.2 * c.title_font);
    c.title_y = H - 6 - 2 * line;
    c.plot.top -= line + 4;
  }
  // The y title sits 12 px above the axes' top: below the title's lowest line.
  const int axis_font = std::max(kSmallestFontPx, H / 45);
  c.plot.top = std::min(c.plot.top, c.title_y - 2 - 12 - static_cast<int>(std::ceil(1.2 * axis_font)));
  return c;
}

template <class AnySeries>
std::vector<std::string> legend_names(const std::vector<AnySeries>& series) {
  std::vector<std::string> names;
  for (const auto& s : series)
    if (!s.name.empty()) names.push_back(s.name);
  return names;
}

// numbers: the axes label their ticks (a log chart labels its decades itself).
Frame frame(HeadlessContext& ctx, const std::string& title, double x_lo, double x_hi, double y_lo, double y_hi,
            const std::string& x_title, const std::string& y_title, const std::vector<Series>& series, int x_labels,
            bool numbers = true, const std::vector<std::string>& glyphs = {}) {
  const int W = ctx.width(), H = ctx.height();
  const ChartLayout layout = chart_layout(W, H, title, legend_names(series));
  const PixelRect plot = layout.plot;
  if (!(y_hi > y_lo)) y_hi = y_lo + 1;
  int y_labels = 6;
  if (numbers) nice_range(y_lo, y_hi, y_labels);
  else y_labels = 0;
  // An x range of whole quarters (a drive cycle in degrees) is labelled as it is.
  const double quarter = (x_hi - x_lo) / 4;
  if (x_labels > 0 && !(quarter == std::round(quarter) && x_lo == std::round(x_lo))) nice_range(x_lo, x_hi, x_labels);
  x_lo += 0.0, x_hi += 0.0, y_lo += 0.0, y_hi += 0.0;  // ceil(-1e-9) is -0, which the axis would label "-0"
  const double width = world_width(plot);
  Frame f{std::make_unique<PlaneView>(ctx, WorldRect{0, 0, width, kHeight}, plot), x_lo, x_hi, y_lo, y_hi, width};
  f.view->add_axes({0, 0, width, kHeight}, x_lo, x_hi, y_lo, y_hi, "", "", numbers ? x_labels : 0, numbers ? y_labels : 0);
  // The titles drawn here, clear of the tick labels: under the x axis, above the y axis (beside
  // it, a long title would leave the picture).
  const int font = std::max(kSmallestFontPx, H / 45);
  f.view->add_text(x_title, (plot.left + plot.right) / 2, plot.bottom - 2 * font - 26, font, {25, 25, 25}, 1);
  f.view->add_text(y_title, plot.left - 40, plot.top + 12, font, {25, 25, 25}, 0);
  f.view->add_text(layout.title, plot.left, layout.title_y, layout.title_font, {20, 20, 20});
  std::vector<std::string> names, listed_glyphs;
  std::vector<Rgb> colours;
  for (std::size_t k = 0; k < series.size(); ++k)
    if (!series[k].name.empty()) {  // unnamed: drawn, not listed
      names.push_back(series[k].name), colours.push_back(series[k].colour);
      listed_glyphs.push_back(k < glyphs.size() ? glyphs[k] : "");
    }
  f.view->add_legend(names, colours, plot.right + 30, plot.top, std::max(kSmallestFontPx, H / 52), listed_glyphs);
  return f;
}
}  // namespace

Image draw_lines(HeadlessContext& ctx, const std::string& title, const std::vector<double>& x, const std::string& x_title,
                 const std::string& y_title, const std::vector<Series>& series) {
  double lo = 0, hi = 0;
  for (const auto& s : series)
    for (double v : s.y)
      if (std::isfinite(v)) lo = std::min(lo, v), hi = std::max(hi, v);
  // A series at 0 throughout (a lid never touched) lies on the axis, hidden: its legend says so.
  std::vector<Series> listed = series;
  for (auto& s : listed)
    if (std::any_of(s.y.begin(), s.y.end(), [](double v) { return v == 0; }) &&
        std::all_of(s.y.begin(), s.y.end(), [](double v) { return !std::isfinite(v) || v == 0; }))
      s.name += " (0 throughout)";
  Frame f = frame(ctx, title, x.front(), x.back(), lo, hi, x_title, y_title, listed, 5);
  if (lo < 0 && hi > 0) f.view->add_polyline({0, f.width}, {f.wy(0), f.wy(0)}, {160, 160, 160}, 1);  // the zero line
  for (const auto& s : series) {
    // A NaN ends a piece of the line: a series drawn only where it is defined.
    std::vector<double> wx, wy;
    auto draw = [&] {
      if (wx.size() > 1) f.view->add_polyline(wx, wy, s.colour, std::max(2, ctx.height() / 300));
      wx.clear(), wy.clear();
    };
    for (std::size_t k = 0; k < x.size() && k < s.y.size(); ++k)
      if (std::isfinite(s.y[k])) wx.push_back(f.wx(x[k])), wy.push_back(f.wy(s.y[k]));
      else draw();
    draw();
  }
  return f.view->render();
}

Image draw_stacked_bars(HeadlessContext& ctx, const std::string& title, const std::vector<double>& x, const std::string& x_title,
                        const std::string& y_title, const std::vector<Series>& stacks) {
  double hi = 0;
  for (std::size_t k = 0; k < x.size(); ++k) {
    double sum = 0;
    for (const auto& s : stacks) sum += std::max(0.0, s.y[k]);
    hi = std::max(hi, sum);
  }
  const double step = x.size() > 1 ? x[1] - x[0] : 1.0;
  Frame f = frame(ctx, title, x.front() - 0.5 * step, x.back() + 0.5 * step, 0, 1.05 * hi, x_title, y_title, stacks, 0);
  for (std::size_t k = 0; k < x.size(); ++k) {
    char label[32];
    std::snprintf(label, sizeof label, "%g", x[k]);  // each bar labelled under itself
    f.view->add_text(label, static_cast<int>(f.view->px_x(f.wx(x[k]))), static_cast<int>(f.view->px_y(0)) - ctx.height() / 22,
                     std::max(10, ctx.height() / 45), {25, 25, 25}, 1);
    double base = 0;
    for (const auto& s : stacks) {
      const double top = base + std::max(0.0, s.y[k]);
      f.view->add_filled_rectangle({f.wx(x[k] - 0.4 * step), f.wy(base), f.wx(x[k] + 0.4 * step), f.wy(top)}, s.colour);
      base = top;
    }
  }
  return f.view->render();
}

std::vector<double> log_ticks(double lo, double hi) {
  // Within a factor of 2.5 the 1-2-5 values could leave the points a third of the axis (30-44 Hz on
  // 20-50): even steps of 1, 2 or 5 x 10^n instead, the finer one where the coarser's ends would
  // leave more than kBlankEnd of the axis empty (0.145-0.29 on 0.1-0.3), up to kMostTicks ticks.
  // The ends beyond the data by a margin (a point on the axis line is half hidden).
  const double margin = 0.03 * std::max(hi - lo, 0.3);
  if (hi > lo && hi - lo < std::log10(2.5)) {
    constexpr double kBlankEnd = 0.15, kPastATick = 1e-3;
    constexpr int kMostTicks = 12;
    const double a = std::pow(10.0, lo - margin), b = std::pow(10.0, hi + margin);
    std::vector<double> best;
    for (double step = one_two_five_at_least((b - a) / 5); step > 0;) {
      const double first = std::floor(a / step + kPastATick) * step, last = std::ceil(b / step - kPastATick) * step;
      const long n = std::lround((last - first) / step) + 1;
      if (!(first > 0) || n > kMostTicks) break;
      best.clear();
      for (long k = 0; k < n; ++k) best.push_back(std::log10(first + k * step));
      const double span = best.back() - best.front();
      if (std::log10(a) - best.front() <= kBlankEnd * span && best.back() - std::log10(b) <= kBlankEnd * span) break;
      step = one_two_five_at_most(0.99 * step);  // the next finer 1-2-5 step
    }
    if (best.size() >= 2) return best;
  }
  // The ends on the round values nearest outside that (15-150 Hz ends on 12-200, not 10-200), the
  // ticks between them on the 1-2-5 values.
  lo -= margin, hi += margin;
  auto values = [&](std::initializer_list<double> mantissas) {
    std::vector<double> all;
    for (int e = static_cast<int>(std::floor(lo)) - 1; e <= static_cast<int>(std::ceil(hi)); ++e)
      for (double m : mantissas) all.push_back(std::log10(m) + e);
    return all;
  };
  double first = 0, last = 0;
  for (double v : values({1.0, 1.2, 1.5, 2.0, 2.5, 3.0, 4.0, 5.0, 6.0, 7.0, 8.0})) {
    if (v <= lo + 1e-9) first = v;
    if (v >= hi - 1e-9) {
      last = v;
      break;
    }
  }
  std::vector<double> t{first};
  for (double v : values({1.0, 2.0, 5.0}))
    if (v > first + 1e-9 && v < last - 1e-9) t.push_back(v);
  t.push_back(last > first ? last : first + std::log10(1.5));
  if (t.back() - t.front() > 2.01) {  // the same ends, the decades alone between them
    std::vector<double> d{t.front()};
    for (double e = std::floor(t.front() + 1e-9) + 1; e < t.back() - 1e-9; e += 1) d.push_back(e);
    d.push_back(t.back());
    t = d;
  }
  return t;
}
bool end_label_crowded(const std::vector<double>& tick_px, std::size_t k, double room_px) {
  if (tick_px.size() < 3 || (k != 0 && k + 1 != tick_px.size())) return false;
  return std::fabs(tick_px[k] - tick_px[k == 0 ? 1 : k - 1]) < room_px;
}
namespace {
// A tick's value as written: plainly from 0.001 to 10^4, else as 2×10 with its power of ten
// apart, drawn raised at nearly the digits' size (superscript glyphs are too small to read).
struct TickText {
  std::string base, power;  // power: "" for a plain value
};
TickText tick_text(double log_value) {
  const double v = std::pow(10.0, log_value);
  char b[32];
  if (v >= 1e-3 && v < 1e5) {
    std::snprintf(b, sizeof b, "%g", v);
    return {b, ""};
  }
  const int e = static_cast<int>(std::floor(log_value + 1e-9));
  const double mantissa = std::round(v / std::pow(10.0, e) * 1000) / 1000;  // narrow axes step by 0.05 x 10^e
  const std::string power = (e < 0 ? "−" : "") + std::to_string(std::abs(e));
  if (mantissa == 1) return {"10", power};
  std::snprintf(b, sizeof b, "%g×10", mantissa);
  return {b, power};
}
int power_font(int font) { return std::max(kSmallestFontPx, 4 * font / 5); }
int tick_width_px(const TickText& t, int font) {
  return PlaneView::text_width_px(t.base, font) + (t.power.empty() ? 0 : PlaneView::text_width_px(t.power, power_font(font)));
}
// align as add_text's: 0 starts the text at x, 1 centres it there, 2 ends it there. A label whose
// raised power would cover a text already drawn (the y title above the top tick) is left out.
void add_tick_text(PlaneView& view, const TickText& t, int x, int y, int font, Rgb ink, int align) {
  if (t.power.empty()) {
    view.add_text(t.base, x, y, font, ink, align);
    return;
  }
  const int left = x - (align == 0 ? 0 : align == 1 ? tick_width_px(t, font) / 2 : tick_width_px(t, font));
  const int power_x = left + PlaneView::text_width_px(t.base, font) + 1, power_y = y + font / 2;
  if (!view.clear_of_text(PlaneView::estimated_box(t.power, power_x, power_y, power_font(font), 0))) return;
  view.add_text(t.base, left, y, font, ink, 0);
  view.add_text(t.power, power_x, power_y, power_font(font), ink, 0);
}
}  // namespace

Image draw_log_log(HeadlessContext& ctx, const std::string& title, const std::string& x_title, const std::string& y_title,
                   const std::vector<PointSeries>& series, const std::vector<LevelLine>& lines, std::pair<double, double> y_covers,
                   const std::vector<double>& x_ticks) {
  double xl = 1e300, xh = -1e300, yl = 1e300, yh = -1e300;
  auto take_y = [&](double v) {
    if (v > 0) yl = std::min(yl, std::log10(v)), yh = std::max(yh, std::log10(v));
  };
  for (const auto& s : series)
    for (std::size_t k = 0; k < s.x.size(); ++k)
      if (s.x[k] > 0 && s.y[k] > 0) {
        xl = std::min(xl, std::log10(s.x[k])), xh = std::max(xh, std::log10(s.x[k]));
        take_y(s.y[k]);
        if (k < s.y_hi.size()) take_y(s.y_hi[k]);
        if (k < s.y_lo.size()) take_y(s.y_lo[k]);
      }
  for (const auto& l : lines) take_y(l.y);
  if (xh >= xl) take_y(y_covers.first), take_y(y_covers.second);
  if (!(xh >= xl)) xl = 0, xh = 1, yl = 0, yh = 1;  // nothing to draw: empty axes
  // Ends and ticks on the 1-2-5 values around the points; names at the curves' ends need room right
  // of the last points, inside the chart (beyond it is the legend).
  const bool end_labels = std::any_of(series.begin(), series.end(), [](const PointSeries& s) { return !s.end_label.empty(); });
  std::vector<double> xt = log_ticks(xl, xh);
  const std::vector<double> yt = log_ticks(yl, yh);
  if (!x_ticks.empty() && x_ticks.size() <= static_cast<std::size_t>(kMostXTicks)) {  // the given values between the same ends
    std::vector<double> t{xt.front()};
    for (double v : x_ticks)
      if (v > 0 && std::log10(v) > xt.front() + 1e-9 && std::log10(v) < xt.back() - 1e-9) t.push_back(std::log10(v));
    std::sort(t.begin() + 1, t.end());
    t.push_back(xt.back());
    xt = t;
  }
  const double last_x = xh;
  xl = xt.front(), xh = xt.back(), yl = yt.front(), yh = yt.back();
  if (end_labels) {  // past the last tick where it must be: the leader and the widest name right of the last point
    const int font = std::max(kSmallestFontPx, ctx.height() / 50);
    int widest = 0;
    for (const auto& s : series) {
      const PixelRect b = PlaneView::estimated_box(s.end_label, 0, 0, font, 0);
      widest = std::max(widest, b.right - b.left);
    }
    const PixelRect plot = chart_layout(ctx.width(), ctx.height(), title, legend_names(series)).plot;
    const double room = std::min(0.5, (28 + 3 + widest + 6) / double(plot.right - plot.left));  // of the axis' width
    xh = std::max(xh, (last_x - room * xl) / (1 - room));
  }
  std::vector<Series> legend;
  std::vector<std::string> glyphs;  // a series with neither marks nor a line is listed by its first label
  for (const auto& s : series) {
    legend.push_back({s.name, {}, s.colour});
    glyphs.push_back(!s.marked && !s.joined && !s.labels.empty() ? s.labels.front() : "");
  }
  Frame f = frame(ctx, title, xl, xh, yl, yh, x_title, y_title, legend, 0, false, glyphs);
  // The ticks labelled with their values, a light grid line at each.
  const int font = std::max(kSmallestFontPx, ctx.height() / 50);
  const Rgb grid{215, 215, 215}, ink{25, 25, 25};
  // An end's label only where it keeps clear of its neighbour's (x: their half widths and a gap).
  std::vector<double> x_px, y_px;
  double x_room = 0;
  for (double v : xt) x_px.push_back(f.view->px_x(f.wx(v))), x_room = std::max<double>(x_room, tick_width_px(tick_text(v), font));
  for (double v : yt) y_px.push_back(f.view->px_y(f.wy(v)));
  // The interior labels left to right, each clear of the one before, and the last one always (a
  // sweep's highest frequency), those before it too near it left out.
  std::vector<char> shown(xt.size(), 1);
  if (xt.size() > 3) {
    double last_label_px = -1e300;
    for (std::size_t k = 1; k + 1 < xt.size(); ++k)
      if ((shown[k] = x_px[k] - last_label_px >= x_room + 8)) last_label_px = x_px[k];
    const std::size_t top = xt.size() - 2;
    shown[top] = 1;
    for (std::size_t k = top - 1; k >= 1 && x_px[top] - x_px[k] < x_room + 8; --k) shown[k] = 0;
  }
  for (std::size_t k = 0; k < xt.size(); ++k) {
    const double v = xt[k], x = f.wx(v);
    if (v > xl && v < xh) f.view->add_polyline({x, x}, {0, kHeight}, grid, 1);
    if (!shown[k]) continue;
    if (!end_label_crowded(x_px, k, x_room + 8))
      add_tick_text(*f.view, tick_text(v), static_cast<int>(f.view->px_x(x)), static_cast<int>(f.view->px_y(0)) - font - 10, font, ink, 1);
  }
  for (std::size_t k = 0; k < yt.size(); ++k) {
    const double v = yt[k], y = f.wy(v);
    if (v > yl && v < yh) f.view->add_polyline({0, f.width}, {y, y}, grid, 1);
    if (!end_label_crowded(y_px, k, font + 4))
      add_tick_text(*f.view, tick_text(v), static_cast<int>(f.view->px_x(0)) - 8, static_cast<int>(f.view->px_y(y)) - font / 2, font, ink, 2);
  }
  for (const auto& l : lines) {
    if (!(l.y > 0)) continue;
    const double y = f.wy(std::log10(l.y));
    f.view->add_polyline({0, f.width}, {y, y}, l.colour, 2);
    f.view->add_text(l.label, static_cast<int>(f.view->px_x(f.width)) - 6, static_cast<int>(f.view->px_y(y)) + 4, font, l.colour, 2);
  }
  // A point's label above right of it, else where it first stays inside the chart and off the texts
  // already drawn (a level line's label, another point's): above left, below right, below left.
  // Where it can, a place that no series' line or level line crosses either: no label struck through.
  const int chart_right = static_cast<int>(f.view->px_x(f.width));
  std::vector<std::array<double, 4>> segments;  // the joined series' lines, in pixels
  for (const auto& s : series) {
    if (!s.joined) continue;
    double last_x = 0, last_y = 0;
    bool have_last = false;
    for (std::size_t k = 0; k < s.x.size(); ++k) {
      if (std::isnan(s.y[k])) have_last = false;  // a break in the line
      if (!(s.x[k] > 0 && s.y[k] > 0)) continue;
      const double px = f.view->px_x(f.wx(std::log10(s.x[k]))), py = f.view->px_y(f.wy(std::log10(s.y[k])));
      if (have_last) segments.push_back({last_x, last_y, px, py});
      last_x = px, last_y = py, have_last = true;
    }
  }
  for (const auto& l : lines)
    if (l.y > 0) {
      const double py = f.view->px_y(f.wy(std::log10(l.y)));
      segments.push_back({f.view->px_x(0), py, f.view->px_x(f.width), py});
    }
  auto struck = [&](const PixelRect& b) {
    for (const auto& seg : segments) {
      const double x0 = seg[0], y0 = seg[1], x1 = seg[2], y1 = seg[3];  // not bindings: clang 14 cannot capture those
      // The segment clipped to the box's x range, then its y range there against the box's.
      const double lo = std::max<double>(b.left, std::min(x0, x1)), hi = std::min<double>(b.right, std::max(x0, x1));
      if (lo > hi) continue;
      auto y_at = [&](double x) { return x1 == x0 ? y0 : y0 + (y1 - y0) * (x - x0) / (x1 - x0); };
      const double ya = x1 == x0 ? std::min(y0, y1) : y_at(lo), yb = x1 == x0 ? std::max(y0, y1) : y_at(hi);
      if (std::max(ya, yb) >= b.bottom && std::min(ya, yb) <= b.top) return true;
    }
    return false;
  };
  auto label_point = [&](const std::string& t, double x, double y, const Rgb& colour) {
    const int px = static_cast<int>(f.view->px_x(x)), py = static_cast<int>(f.view->px_y(y));
    const std::array<std::array<int, 3>, 4> places = {{{px + 8, py + 4, 0}, {px - 8, py + 4, 2}, {px + 8, py - font - 6, 0},
                                                       {px - 8, py - font - 6, 2}}};
    for (const bool avoid_lines : {true, false})
      for (const auto& [lx, ly, align] : places) {
        const PixelRect box = PlaneView::estimated_box(t, lx, ly, font, align);
        if (box.right <= chart_right && f.view->clear_of_text(box) && !(avoid_lines && struck(box))) {
          f.view->add_text(t, lx, ly, font, colour, align);
          return;
        }
      }
    f.view->add_text(t, px + 8, py + 4, font, colour);
  };
  const double mark = 0.008;
  for (const auto& s : series) {
    std::vector<double> wx, wy;
    auto line = [&] {
      if (s.joined && wx.size() > 1) f.view->add_polyline(wx, wy, s.colour, std::max(2, ctx.height() / 300));
      wx.clear(), wy.clear();
    };
    for (std::size_t k = 0; k < s.x.size(); ++k) {
      if (std::isnan(s.y[k])) line();  // a break: the points either side are not joined
      if (!(s.x[k] > 0 && s.y[k] > 0)) continue;
      const double x = f.wx(std::log10(s.x[k])), y = f.wy(std::log10(s.y[k]));
      wx.push_back(x), wy.push_back(y);
      if (k < s.y_hi.size() && s.y_hi[k] > 0) {
        const double lo = k < s.y_lo.size() && s.y_lo[k] > 0 ? f.wy(std::log10(s.y_lo[k])) : 0.0;
        f.view->add_polyline({x, x}, {lo, f.wy(std::log10(s.y_hi[k]))}, s.colour, 1.5);
      }
      if (s.marked && k < s.bound.size() && s.bound[k]) {  // a triangle pointing down: below this
        f.view->add_filled_polygon({x - 1.3 * mark, x + 1.3 * mark, x}, {y + mark, y + mark, y - 1.3 * mark}, s.colour, 1);
      } else if (s.marked && k < s.open.size() && s.open[k]) {  // an open square, whole over the lines: a less sure value
        f.view->add_filled_rectangle({x - mark, y - mark, x + mark, y + mark}, s.colour, 1);
        f.view->add_filled_rectangle({x - mark / 2, y - mark / 2, x + mark / 2, y + mark / 2}, {255, 255, 255}, 2);
      } else if (s.marked) {
        f.view->add_filled_rectangle({x - mark, y - mark, x + mark, y + mark}, s.colour);
      }
      if (k < s.labels.size() && !s.labels[k].empty()) {
        if (s.marked)
          label_point(s.labels[k], x, y, s.colour);
        else  // the label is the mark: on the point
          f.view->add_text(s.labels[k], static_cast<int>(f.view->px_x(x)), static_cast<int>(f.view->px_y(y)) - font / 2, font,
                           s.colour, 1);
      }
    }
    line();
  }
  // Direct labels: each at its series' last point, moved up or down only as far as it takes to clear
  // its neighbours (a line of labels spread by at least a text's height, kept between the chart's
  // bottom and top where they fit, the top first), tied to its point by a short leader.
  struct End {
    double x, y, label_y;  // world units
    const PointSeries* s;
  };
  std::vector<End> ends;
  for (const auto& s : series) {
    if (s.end_label.empty()) continue;
    for (std::size_t k = s.x.size(); k-- > 0;)
      if (s.x[k] > 0 && s.y[k] > 0) {
        const double y = f.wy(std::log10(s.y[k]));
        ends.push_back({f.wx(std::log10(s.x[k])), y, y, &s});
        break;
      }
  }
  if (!ends.empty()) {
    std::sort(ends.begin(), ends.end(), [](const End& a, const End& b) { return a.y < b.y; });
    const double gap = (font + 3) / (f.view->px_y(kHeight) - f.view->px_y(0)) * kHeight;
    ends.front().label_y = std::max(ends.front().label_y, 0.5 * gap);
    for (std::size_t i = 1; i < ends.size(); ++i) ends[i].label_y = std::max(ends[i].label_y, ends[i - 1].label_y + gap);
    const double top = kHeight - 0.5 * gap;
    if (ends.back().label_y > top) {  // pushed out of the chart: the line of labels moved down from the top
      ends.back().label_y = top;
      for (std::size_t i = ends.size() - 1; i-- > 0;) ends[i].label_y = std::min(ends[i].label_y, ends[i + 1].label_y - gap);
    }
    const double px = f.width / (f.view->px_x(f.width) - f.view->px_x(0));  // a pixel, in world units
    for (const End& e : ends) {
      // Out of the point level, then across to the label: the leader leaves from where the line ends.
      f.view->add_polyline({e.x, e.x + 8 * px, e.x + 28 * px}, {e.y, e.y, e.label_y}, e.s->colour, 1);
      // The text a shade darker than the line: the light end of the sequential map is faint on white.
      const Rgb ink{static_cast<unsigned char>(0.75 * e.s->colour.r), static_cast<unsigned char>(0.75 * e.s->colour.g),
                    static_cast<unsigned char>(0.75 * e.s->colour.b)};
      f.view->add_text(e.s->end_label, static_cast<int>(f.view->px_x(e.x + 28 * px)) + 3,
                       static_cast<int>(f.view->px_y(e.label_y)) - font / 2, font, ink, 0);
    }
  }
  return f.view->render();
}

Image draw_ranking(HeadlessContext& ctx, const std::string& title, const std::string& x_title, const std::vector<RankedEntry>& rows,
                   const std::vector<std::string>& legend_names, const std::vector<Rgb>& legend_colours) {
  const int W = ctx.width(), H = ctx.height();
  double hi = 0;
  for (const auto& r : rows) hi = std::max({hi, r.value, r.hi});
  if (!(hi > 0)) hi = 1;
  double lo = 0;
  int labels = 6;
  nice_range(lo, hi, labels);
  const int n = std::max<int>(1, static_cast<int>(rows.size()));
  const PixelRect plot{std::max(300, W / 4), std::max(70, H / 8), W - std::max(260, W / 4), H - std::max(60, H / 9)};
  const double width = world_width(plot);
  PlaneView view(ctx, WorldRect{0, 0, width, kHeight}, plot);
  view.add_axes({0, 0, width, kHeight}, lo, hi, 0, 1, "", "", labels, 0);
  const int font = std::max(kSmallestFontPx, H / 50);
  const double row_h = kHeight / n;
  auto wx = [&](double v) { return (v - lo) / (hi - lo) * width; };
  for (int k = 0; k < static_cast<int>(rows.size()); ++k) {
    const RankedEntry& r = rows[k];
    const double y = kHeight - (k + 0.5) * row_h;
    view.add_polyline({wx(std::max(lo, r.lo)), wx(r.hi)}, {y, y}, r.colour, 3);
    view.add_filled_rectangle({wx(r.value) - 0.008, y - 0.3 * row_h, wx(r.value) + 0.008, y + 0.3 * row_h}, r.colour);
    view.add_text(r.label, static_cast<int>(view.px_x(0)) - 10, static_cast<int>(view.px_y(y)) - font / 2, font, {25, 25, 25}, 2);
  }
  view.add_text(x_title, (plot.left + plot.right) / 2, plot.bottom - 2 * font - 22, font, {25, 25, 25}, 1);
  const int title_font = std::max(14, H / 40);
  const PlaneView::FittedTitle t = PlaneView::fitted_title(title, 30, W, title_font);
  const int title_y = t.lines == 2 ? H - 6 - 2 * static_cast<int>(1.2 * title_font) : H - std::max(30, H / 16);
  view.add_text(t.text, 30, title_y, title_font, {20, 20, 20});
  view.add_legend(legend_names, legend_colours, plot.right + 30, plot.top, std::max(kSmallestFontPx, H / 52));
  return view.render();
}

}  // namespace rheomap::render
