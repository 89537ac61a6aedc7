#include "render/field_picture.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "render/round_numbers.hpp"

namespace rheomap::render {

Image draw_field(HeadlessContext& ctx, const PlaneGrid& g, const std::vector<double>& values, const std::vector<double>& vx,
                 const std::vector<double>& vz, const FieldStyle& s) {
  const int W = ctx.width(), H = ctx.height();
  const int bar_w = std::max(90, W / 8);
  // A title too long for the picture breaks after its first colon (the quantity, then the point),
  // and the plot makes room for its second line.
  const int font = std::max(12, H / 36);
  std::string title = s.title;
  const auto colon = title.find(": ");
  const bool wrap = colon != std::string::npos && PlaneView::estimated_box(title, std::max(60, W / 14), 0, font, 0).right > W - 10;
  if (wrap) title.replace(colon, 2, ":\n");
  const PixelRect plot{std::max(60, W / 14), std::max(60, H / 7), W - bar_w - std::max(20, W / 30),
                       H - std::max(40, H / 9) - (wrap ? font + 22 : 0)};
  const WorldRect box{0, 0, s.box_width_m, s.box_height_m};
  PlaneView view(ctx, box, plot);
  view.add_scalar_field(g, values, s.map, s.lo, s.hi);
  // Arrows about kArrowSpacingPx apart on the screen whatever the box's shape (a count per box
  // drew a tall box's arrows as dots), the longest as long as their spacing.
  constexpr double kArrowSpacingPx = 36;
  double arrow_scale = 0, arrow_max_m_s = 0;
  if (!vx.empty()) {
    const double cell_px = std::min(g.dx, g.dz) * view.px_per_m();
    const int step = std::max(1, static_cast<int>(std::lround(kArrowSpacingPx / cell_px)));
    std::vector<double> ax(vx.size(), 0.0), az(vz.size(), 0.0);
    for (int k = step / 2; k < g.nz; k += step)
      for (int i = step / 2; i < g.nx; i += step) {
        const std::size_t c = static_cast<std::size_t>(k) * g.nx + i;
        if (!std::isfinite(vx[c]) || !std::isfinite(vz[c])) continue;
        ax[c] = vx[c], az[c] = vz[c];
        arrow_max_m_s = std::max(arrow_max_m_s, std::hypot(vx[c], vz[c]));
      }
    arrow_scale = s.arrow_m_per_unit > 0 ? s.arrow_m_per_unit
                                         : (arrow_max_m_s > 0 ? 0.9 * step * std::min(g.dx, g.dz) / arrow_max_m_s : 0);
    view.add_arrows(g, ax, az, arrow_scale, {20, 20, 20});
  }
  view.add_rectangle(box, {40, 40, 40}, std::max(1.5, H / 360.0));
  view.add_axes(box, "x [mm]", "z [mm]");
  // A robust range leaves the few cells above it in the top colour: the bar says so.
  const bool clipped = std::any_of(values.begin(), values.end(), [&](double v) { return v > s.hi; });
  view.add_colour_bar(s.map, s.lo, s.hi, s.quantity,
                      {W - bar_w + 5, plot.bottom + H / 20, W - std::max(10, W / 60), plot.top - H / 20}, clipped);
  if (arrow_max_m_s > 0 && arrow_scale > 0) {  // the arrows' key: a round speed's arrow, right of the x axis's title
    const double key = one_two_five_at_most(arrow_max_m_s);
    const int fs = std::max(kSmallestFontPx, H / 55), y = plot.bottom - 2 * std::max(12, H / 45) - 10;
    char b[32];
    std::snprintf(b, sizeof b, "%g m/s", key);
    // Under the box's right end (a tall box is drawn narrow in the middle of the picture).
    const int text_left = static_cast<int>(view.px_x(box.x1)) - PlaneView::estimated_box(b, 0, 0, fs, 0).right;
    const double length_px = key * arrow_scale * view.px_per_m();  // the arrow centred on its point
    const double wx = (text_left - 8 - length_px / 2 - view.px_x(0)) / view.px_per_m(), wz = (y + fs / 2 - view.px_y(0)) / view.px_per_m();
    view.add_arrows({1, 1, wx, wz, 0, 0}, {key}, {0.0}, arrow_scale, {20, 20, 20});
    view.add_text(b, text_left, y, fs, {20, 20, 20});
  }
  view.add_text(title, plot.left, H - std::max(28, H / 16) - (wrap ? font + 4 : 0), font, {20, 20, 20});
  return view.render();
}

}  // namespace rheomap::render
