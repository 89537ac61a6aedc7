#pragma once
// Colour maps for scalars: perceptual sequential (viridis-like) and diverging (blue-white-red),
// fixed ranges so pictures compare across frames and runs.
#include <array>
#include <string>

class vtkLookupTable;

namespace rheomap::render {

enum class ColourMap { Sequential, Diverging };

struct Rgb {
  unsigned char r, g, b;
};

Rgb map_colour(ColourMap map, double t);  // t in [0, 1], clamped
// A VTK lookup table over [lo, hi] with 256 entries of the map; log: spaced evenly in log10 (lo > 0).
vtkLookupTable* new_lookup_table(ColourMap map, double lo, double hi, bool log = false);

}  // namespace rheomap::render
