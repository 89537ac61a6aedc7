#pragma once
#include <string>
#include <vector>

namespace rheomap {
// The packing-fraction pictures' colour top: 0.65 (about random close packing) for every bed, so
// that beds compare picture to picture, but a dilute one (99th percentile below 0.15) to the round
// 1-2-5 value above its own 99th percentile, which it is then said to be.
constexpr double kPackingColourTop = 0.65, kDilutePackingFraction = 0.15;
double packing_colour_top(const std::vector<double>& phi);

// A temperature's or speed's colour scale: 0 to the 99th percentile of the cells; where the 1st
// percentile is more than kLogScaleSpan below that, or the median more than kMedianSpan below it
// (half the cells in the scale's bottom fifth: a hot rim round a cold core), log10 from the 1st
// percentile (at most kLogScaleDepth down).
constexpr double kLogScaleSpan = 100, kMedianSpan = 5, kLogScaleDepth = 1e4;
struct FieldScale {
  double lo, hi;
  bool log;
};
FieldScale field_colour_scale(const std::vector<double>& values);

// DIR/fields.h5 -> DIR/fields/*.png. Returns the exit code (2: no fields.h5, with a message).
int draw_fields(const std::string& dir, const std::string& gl, int width, int height, bool quiet);
}  // namespace rheomap
