#include "render/colour_map.hpp"

#include <vtkLookupTable.h>

#include <algorithm>
#include <cmath>

namespace rheomap::render {
namespace {
// Control points (t, r, g, b); viridis at 9 stops, a blue-white-red diverging map at 5.
constexpr double kViridis[][4] = {{0.0, 68, 1, 84},      {0.125, 71, 44, 122},  {0.25, 59, 81, 139},
                                  {0.375, 44, 113, 142}, {0.5, 33, 144, 141},   {0.625, 39, 173, 129},
                                  {0.75, 92, 200, 99},   {0.875, 170, 220, 50}, {1.0, 253, 231, 37}};
constexpr double kDiverging[][4] = {
    {0.0, 33, 102, 172}, {0.25, 103, 169, 207}, {0.5, 247, 247, 247}, {0.75, 239, 138, 98}, {1.0, 178, 24, 43}};

template <std::size_t N>
Rgb interpolate(const double (&stops)[N][4], double t) {
  t = std::clamp(t, 0.0, 1.0);
  std::size_t k = 0;
  while (k + 2 < N && t > stops[k + 1][0]) ++k;
  const double u = (t - stops[k][0]) / (stops[k + 1][0] - stops[k][0]);
  auto c = [&](int i) { return static_cast<unsigned char>(std::lround(stops[k][i] + u * (stops[k + 1][i] - stops[k][i]))); };
  return {c(1), c(2), c(3)};
}
}  // namespace

Rgb map_colour(ColourMap map, double t) {
  return map == ColourMap::Sequential ? interpolate(kViridis, t) : interpolate(kDiverging, t);
}

vtkLookupTable* new_lookup_table(ColourMap map, double lo, double hi, bool log) {
  vtkLookupTable* lut = vtkLookupTable::New();
  lut->SetNumberOfTableValues(256);
  if (log) lut->SetScaleToLog10();
  lut->SetTableRange(lo, hi);
  for (int i = 0; i < 256; ++i) {
    const Rgb c = map_colour(map, i / 255.0);
    lut->SetTableValue(i, c.r / 255.0, c.g / 255.0, c.b / 255.0, 1.0);
  }
  lut->SetUseBelowRangeColor(false);
  lut->SetUseAboveRangeColor(false);
  return lut;
}

}  // namespace rheomap::render
