#pragma once
// What every map of a sweep shares: the colours of the phases (the legend's order, "failed"
// last), the axes' titles, and the labels along a plane's frame.
#include <string>
#include <utility>
#include <vector>

#include "maps/sweep/sweep_table.hpp"
#include "render/colour_map.hpp"
#include "render/plane_view.hpp"

namespace rheomap {

// The maps' categories: each phase in the order of kPhases, then "failed"; names and colours.
const std::vector<std::pair<std::string, render::Rgb>>& category_colours();
// A point's category: index into category_colours(), -1 for a point not run (or not analysed).
int map_category(const SweepTable::Point& p);

std::string axis_title(const std::string& key);  // "A [mm]", "f [Hz]", "Gamma", ... or the key
// A plane draws its points a cell apart whatever their values: "" for values in even steps,
// " (log scale)" for even ratios, else " (points evenly spaced, not to scale)", said after the
// axis title so that no one reads a setting between points off a ruler.
std::string axis_spacing_note(const std::vector<double>& values);
// An axis at one of its values, as a title says it: "gap Ly = 5 mm", "spheres = 2000".
std::string axis_value_phrase(const std::string& key, const std::string& value);
// Where a non-drive axis is varied, a point's values on those axes, for naming the points of a
// chart whose x is Gamma: the value alone where one such axis is ("0.6", "5 mm"), else each axis
// named ("gap Ly = 5 mm, d = 2 mm"); "" where every axis is the drive.
std::string design_values_phrase(const SweepTable& t, const SweepTable::Point& p);
// The non-drive axes' names, for the chart's title ("wall friction μ_w"); "" where there are none.
std::string design_axes_name(const SweepTable& t);

// A run's phase as a picture's title says it: "bouncing bed", and ", striking the lid" where the
// bed is thrown against it (a slab at the lid is still its phase, but not the same damper).
std::string phase_words(const RunSummary& s);

// A point's psi as the maps print it: "ψ 0.48", "ψ 0.92*" (not converged), or a resting bed's bound "ψ < 0.005".
std::string psi_label(const SweepTable::Point& p);
// psi alone, as a cell prints it under its symbol: "0.48", "~0.48" (inferred), "< 0.005", "0.92*"
// (not converged).
std::string psi_value_label(const SweepTable::Point& p);
// The point's run stopped at its maximum cycles with psi not yet known to the tolerance.
bool not_converged(const SweepTable::Point& p);
// A colour paled towards white: a refined map's inferred cells.
render::Rgb pale(render::Rgb c);

// An axis's value at cell coordinate c (cell k centred at k + 0.5, its value vals[k]): a monotone
// cubic through the centres, so a line of constant Gamma crosses uneven steps (20, 30, 60 Hz)
// smoothly (straight pieces between the centres kinked it at each), straight past the ends at the
// end slopes, and straight between centres of even steps. vals must increase, at least two of them.
double axis_value_at(const std::vector<double>& vals, double c);
// Its inverse: the cell coordinate of value v.
double axis_cell_coordinate(const std::vector<double>& vals, double v);

// Under each column and beside each row of the plane's cells (cell (i, k) spans [i cw, (i+1) cw) x
// [k ch, (k+1) ch) in the view): the axis values, and the axes' titles.
// inset: the frame's margin inside the cells' extent, in cells (the damping contour's frame ends at
// the cells' middles); the axes are labelled along the frame.
void label_plane(render::PlaneView& view, const SweepTable& t, const SweepPlane& p, double cw, double ch, int font,
                 double inset = 0);
// Where a plane places its points along an axis when it draws them by value (the damping contour,
// whose bands run between them): each point's coordinate in cells, the first at 0.5 and the last at
// n - 0.5, to scale in the value (even steps), in its logarithm (even ratios, or uneven steps spanning
// a factor of a few: a frequency axis of 15, 45, 120 Hz), else in the value; and what the axis
// title adds ("" or " (log scale)").
// Values not increasing: a cell apart, as label_plane draws them, and its note.
struct AxisPlacement {
  std::vector<double> at;
  std::string note;
};
AxisPlacement place_by_value(const std::vector<double>& values);
// label_plane with each axis's points at those places (z may be null for a row of points), the
// frame's margins inset_x and inset_z in the view's units.
void label_plane(render::PlaneView& view, const SweepTable& t, const SweepPlane& p, const AxisPlacement& x,
                 const AxisPlacement* z, int font, double inset_x, double inset_z);

}  // namespace rheomap
