#pragma once
// A field picture: a scalar on a grid of the (x, z) plane as a heat map with its colour bar and
// unit, optionally velocity arrows over it, axes in mm and a title.
#include <string>
#include <vector>

#include "render/plane_view.hpp"

namespace rheomap::render {

struct FieldStyle {
  double box_width_m = 0.1, box_height_m = 0.05;
  std::string quantity;  // colour-bar title with its unit, e.g. "packing fraction [-]"
  ColourMap map = ColourMap::Sequential;
  double lo = 0, hi = 1;
  bool log_scale = false;  // colours spaced in log10 over [lo, hi] (0 < lo): a field spanning decades
  std::string title;
  double arrow_m_per_unit = 0;  // 0: the longest arrow drawn as long as the arrows' spacing
  std::string no_arrows_note;   // where no arrows are drawn, why, in the key's place ("" : nothing)
};

// vx, vz empty: no arrows; else one arrow every few cells (zero or non-finite: none there).
Image draw_field(HeadlessContext& ctx, const PlaneGrid& grid, const std::vector<double>& values, const std::vector<double>& vx,
                 const std::vector<double>& vz, const FieldStyle& style);

}  // namespace rheomap::render
