#pragma once
// Charts on the plane view: lines against x, and stacked bars, with axes, legend and title.
#include <string>
#include <utility>
#include <vector>

#include "render/plane_view.hpp"

namespace rheomap::render {

struct Series {
  std::string name;
  std::vector<double> y;  // one value per x (lines) or per bar (stacks)
  Rgb colour;
};

// Lines y(x) for every series over one x; the y range covers all of them (and 0). A NaN leaves a gap;
// a series without a name is drawn but not listed.
Image draw_lines(HeadlessContext& ctx, const std::string& title, const std::vector<double>& x, const std::string& x_title,
                 const std::string& y_title, const std::vector<Series>& series);
// One bar per x label, the series stacked in order (values >= 0).
Image draw_stacked_bars(HeadlessContext& ctx, const std::string& title, const std::vector<double>& x, const std::string& x_title,
                        const std::string& y_title, const std::vector<Series>& stacks);

// Points (x, y) joined in order, each marked and labelled, on log axes labelled in the values
// themselves (0.01, 0.1, 1, ...; both > 0, others left out, a NaN y breaking the line there); an interval [y_lo, y_hi] per point
// drawn as a bar where given (y_lo <= 0: down to the axis, a bound).
struct PointSeries {
  std::string name;
  std::vector<double> x, y;
  std::vector<std::string> labels;  // one per point (may be empty)
  Rgb colour;
  bool joined = true;  // a line through the points in order
  std::vector<double> y_lo, y_hi;  // empty, or one per point
  bool marked = true;              // false: a curve (an exact one), its points not marked; labels drawn on the points
  std::vector<char> open;          // empty, or one per point: 1 draws its mark as an open square
  std::vector<char> bound;         // empty, or one per point: 1 when y is an upper bound, drawn ▼ (the value lies below)
  std::string end_label;           // written right of the last point, spread clear of the other series' (direct labels)
  // An empty series of that name and colour, to be filled point by point.
  static PointSeries named(std::string name, Rgb colour, bool joined = true, bool marked = true) {
    PointSeries s;
    s.name = std::move(name), s.colour = colour, s.joined = joined, s.marked = marked;
    return s;
  }
  // A legend entry with no point of its own, listed by a glyph: a key to the marks ("I": a bar).
  static PointSeries key(std::string glyph, std::string says) {
    PointSeries k = named(std::move(says), {20, 20, 20}, false, false);
    k.labels = {std::move(glyph)};
    return k;
  }
};
// A horizontal line across the chart at y, labelled at its right end (a tolerance).
struct LevelLine {
  double y;
  std::string label;
  Rgb colour;
};
// A log axis's ends and ticks, as log10 values, around the data's [lo, hi] (log10 too): the ends the
// round values (1, 1.2, 1.5, 2, 2.5, 3, 4, ... 8 x 10^n) nearest outside the data and a margin (3 %
// of its span, or of 0.3 decade if less), the ticks between them the 1-2-5 values (1, 2, 5, 10, ...);
// over more than two decades the decades alone between those ends; within a factor of 2.5 even
// 1-2-5 x 10^n steps, the finer one where the coarser would leave more than 15 % of the axis empty
// at an end (at most 12 ticks).
std::vector<double> log_ticks(double lo, double hi);
// Whether tick k (ticks at pixels tick_px), an end, lies within room_px of its neighbour: too near
// for both labels (the end's is left out).
bool end_label_crowded(const std::vector<double>& tick_px, std::size_t k, double room_px);
// y_covers: values the y axis covers besides the points' (panels side by side on one range); <= 0: none.
// x_ticks: values ticked on x between its ends instead of the 1-2-5 ones (a sweep's frequencies;
// used where there are 1 to kMostXTicks of them); a label that would touch the one before it is left
// out, and the last one always kept (those just before it left out instead).
constexpr int kMostXTicks = 12;
Image draw_log_log(HeadlessContext& ctx, const std::string& title, const std::string& x_title, const std::string& y_title,
                   const std::vector<PointSeries>& series, const std::vector<LevelLine>& lines = {},
                   std::pair<double, double> y_covers = {0, 0}, const std::vector<double>& x_ticks = {});

// A ranking: one row per entry, top to bottom in the order given, its value marked and its
// interval [lo, hi] drawn as a bar, the label left of the axis, on a linear x axis from 0.
struct RankedEntry {
  std::string label;
  double value, lo, hi;
  Rgb colour;
};
Image draw_ranking(HeadlessContext& ctx, const std::string& title, const std::string& x_title, const std::vector<RankedEntry>& rows,
                   const std::vector<std::string>& legend_names, const std::vector<Rgb>& legend_colours);

}  // namespace rheomap::render
