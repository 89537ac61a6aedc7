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
  const int font = std::max(kSmallestFontPx, H / 36);
  const PlaneView::FittedTitle fitted = PlaneView::fitted_title(s.title, std::max(60, W / 14), W, font);
  const std::string& title = fitted.text;
  const bool wrap = fitted.lines == 2;
  const PixelRect plot{std::max(60, W / 14), std::max(60, H / 7), W - bar_w - std::max(20, W / 30),
                       H - std::max(40, H / 9) - (wrap ? font + 22 : 0)};
  const WorldRect box{0, 0, s.box_width_m, s.box_height_m};
  PlaneView view(ctx, box, plot);
  view.add_scalar_field(g, values, s.map, s.lo, s.hi, s.log_scale);
  // Arrows about kArrowSpacingPx apart on the screen whatever the box's shape (a count per box
  // drew a tall box's arrows as dots), the longest as long as 0.9 of their spacing; the lattice
  // centred in the box, on cells where such an arrow (centred on its cell) stays inside it.
  constexpr double kArrowSpacingPx = 36;
  double arrow_scale = 0, arrow_max_m_s = 0;
  if (!vx.empty()) {
    auto step_of = [&](double cell_m) { return std::max(1, static_cast<int>(std::lround(kArrowSpacingPx / (cell_m * view.px_per_m())))); };
    const int step_x = step_of(g.dx), step_z = step_of(g.dz);
    const double spacing_m = std::min(step_x * g.dx, step_z * g.dz), half_m = 0.45 * spacing_m;
    auto lattice = [&](int n, int step, double cell_m) {
      const int lo = std::max(0, static_cast<int>(std::ceil(half_m / cell_m - 0.5))), hi = n - 1 - lo;
      std::vector<int> at;
      if (hi < lo) return std::vector<int>{n / 2};  // a box narrower than an arrow: its middle
      const int count = (hi - lo) / step;
      for (int k = 0; k <= count; ++k) at.push_back(lo + ((hi - lo) - count * step) / 2 + k * step);
      return at;
    };
    std::vector<double> ax(vx.size(), 0.0), az(vz.size(), 0.0);
    for (int k : lattice(g.nz, step_z, g.dz))
      for (int i : lattice(g.nx, step_x, g.dx)) {
        const std::size_t c = static_cast<std::size_t>(k) * g.nx + i;
        if (!std::isfinite(vx[c]) || !std::isfinite(vz[c])) continue;
        ax[c] = vx[c], az[c] = vz[c];
        arrow_max_m_s = std::max(arrow_max_m_s, std::hypot(vx[c], vz[c]));
      }
    arrow_scale = s.arrow_m_per_unit > 0 ? s.arrow_m_per_unit : (arrow_max_m_s > 0 ? 0.9 * spacing_m / arrow_max_m_s : 0);
    view.add_arrows(g, ax, az, arrow_scale, {20, 20, 20});
  }
  view.add_rectangle(box, {40, 40, 40}, std::max(1.5, H / 360.0));
  view.add_axes(box, "x [mm]", "z [mm]");
  // A robust range leaves the few cells above it in the top colour: the bar says so.
  const bool clipped = std::any_of(values.begin(), values.end(), [&](double v) { return v > s.hi || (s.log_scale && v < s.lo); });
  view.add_colour_bar(s.map, s.lo, s.hi, s.quantity,
                      {W - bar_w + 5, plot.bottom + H / 20, W - std::max(10, W / 60), plot.top - H / 20}, clipped, s.log_scale);
  // The key's place, on the x title's line: a text (and left of it `lead_px` for the key's arrow)
  // ending under the box's right end (a tall box is drawn narrow in the middle of the picture), or
  // just right of the title where the box is too narrow for both. Returns the text's left end.
  const int key_font = std::max(kSmallestFontPx, H / 55);
  const PixelRect x_title = view.x_title_box(box, "x [mm]");
  const int key_y = x_title.bottom + 2;
  auto key_text = [&](const std::string& text, int lead_px) {
    const int left = std::max(static_cast<int>(view.px_x(box.x1)) - PlaneView::text_width_px(text, key_font), x_title.right + 16 + lead_px);
    view.add_text(text, left, key_y, key_font, {20, 20, 20});
    return left;
  };
  if (arrow_max_m_s > 0 && arrow_scale > 0) {  // the arrows' key: a round speed's arrow
    const double key = one_two_five_at_most(arrow_max_m_s);
    char b[32];
    std::snprintf(b, sizeof b, "%g m/s", key);
    const double length_px = key * arrow_scale * view.px_per_m();
    const int text_left = key_text(b, static_cast<int>(length_px) + 8);
    const double wx = (text_left - 8 - length_px / 2 - view.px_x(0)) / view.px_per_m(),
                 wz = (key_y + key_font / 2 - view.px_y(0)) / view.px_per_m();
    view.add_arrows({1, 1, wx, wz, 0, 0}, {key}, {0.0}, arrow_scale, {20, 20, 20});
  } else if (!s.no_arrows_note.empty()) {  // the key's place says why it is empty
    key_text(s.no_arrows_note, 0);
  }
  view.add_text(title, plot.left, H - std::max(28, H / 16) - (wrap ? font + 4 : 0), font, {20, 20, 20});
  return view.render();
}

}  // namespace rheomap::render
